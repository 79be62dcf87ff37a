// Errors for a name looked up in a list (a key, a profile, a controller or plant type, a signal, a
// distribution): the message suggests the closest valid name when the given one looks like a typo
// of it, and lists the valid names, so a user fixes the mistake without opening the manual.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace indisim {

/// Optimal-string-alignment distance: the fewest insertions, deletions, substitutions and swaps of
/// two adjacent characters that turn `a` into `b` (each character edited at most once).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The name of `names` nearest to `given` (ties: the first), when it is near enough to be a typo:
/// at most max(1, length of `given` / 3) edits, or equal ignoring case; empty otherwise.
std::string closest_name(std::string_view given, const std::vector<std::string>& names);

/// What an error about the unknown name `given` ends with: "; did you mean 'x'? Valid: a, b, c"
/// (the question only when closest_name() finds a name, "; none is valid here" for no names), as
/// in "unknown key; did you mean 'K_x'? Valid: K_x, period_s".
std::string suggestion(std::string_view given, const std::vector<std::string>& names);

}  // namespace indisim
