// Seeded, counter-based random streams: one per signal and purpose, keyed by the run seed.
//
// A stream is identified by the run seed and a name ("sensors.q.noise"); draw n of a stream is a
// pure function of (seed, name, n). Nothing depends on the order in which streams are used, on
// threads or on the deployment, so the same seed gives the same numbers in every process layout.
#pragma once

#include <cstdint>
#include <string_view>

namespace indisim {

/// SplitMix64 finaliser: a bijective 64-bit mixer with good avalanche (Steele et al., 2014).
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// 64-bit FNV-1a of a name, for deriving stream keys.
constexpr std::uint64_t hash_name(std::string_view name) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001B3ull;
  }
  return h;
}

class RandomStream {
 public:
  RandomStream() = default;
  RandomStream(std::uint64_t seed, std::string_view name)
      : key_(mix64(mix64(seed) ^ hash_name(name))) {}

  /// Raw 64 random bits of draw n.
  std::uint64_t bits(std::uint64_t n) const {
    return mix64(key_ ^ mix64(n + 0x632BE59BD9B4E019ull));
  }
  /// Uniform on the open interval (0, 1): never exactly 0 or 1.
  double uniform(std::uint64_t n) const {
    return (static_cast<double>(bits(n) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  /// Standard normal of draw n (Box-Muller on uniforms 2n and 2n+1, cosine branch).
  double normal(std::uint64_t n) const;

 private:
  std::uint64_t key_ = 0;
};

}  // namespace indisim
