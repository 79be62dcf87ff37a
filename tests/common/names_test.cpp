// Suggestions for a misspelt name (common/names.hpp): the edit distance, when a name is near enough
// to be suggested, and the text an error ends with.
#include "common/names.hpp"

#include <gtest/gtest.h>

namespace indisim {
namespace {

// The optimal-string-alignment distance counts one insertion, deletion, substitution or swap of
// neighbours as one edit; kitten -> sitting is the textbook three (Levenshtein 1966).
TEST(Names, EditDistanceCountsEachEditOnce) {
  EXPECT_EQ(edit_distance("indi", "indi"), 0u);
  EXPECT_EQ(edit_distance("indi", "indii"), 1u);   // insertion
  EXPECT_EQ(edit_distance("phlab", "phab"), 1u);   // deletion
  EXPECT_EQ(edit_distance("K_x", "K_u"), 1u);      // substitution
  EXPECT_EQ(edit_distance("phlab", "phalb"), 1u);  // swap of neighbours
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

// A name is suggested within max(1, length / 3) edits, or when it differs only in case; a far name
// is not suggested at all (a wrong guess would mislead more than no guess).
TEST(Names, SuggestsOnlyANameWithinATypoDistance) {
  const std::vector<std::string> types{"indi", "indi_plus", "pid", "pitch_rate_indi"};
  EXPECT_EQ(closest_name("indii", types), "indi");
  EXPECT_EQ(closest_name("PID", types), "pid");
  EXPECT_EQ(closest_name("pitch_rate_indj", types), "pitch_rate_indi");
  EXPECT_EQ(closest_name("lqr", types), "");
  EXPECT_EQ(closest_name("x", {}), "");
}

// The error's ending asks about the suggestion, then lists every valid name in the given order.
TEST(Names, SuggestionAsksAboutTheNearestNameAndListsAll) {
  const std::vector<std::string> kinds{"uniform", "normal", "lognormal"};
  EXPECT_EQ(suggestion("nromal", kinds),
            "; did you mean 'normal'? Valid: uniform, normal, lognormal");
  EXPECT_EQ(suggestion("poisson", kinds), "; valid: uniform, normal, lognormal");
  EXPECT_EQ(suggestion("x", {}), "; none is valid here");
}

}  // namespace
}  // namespace indisim
