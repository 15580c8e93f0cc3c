#include "quicksand/config/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace quicksand {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook example
  EXPECT_EQ(edit_distance("syamlal_obrein", "syamlal_obrien"), 2u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
}

TEST(DidYouMean, SuggestsTheClosestLikelyMisspelling) {
  const std::vector<std::string> names = {"beetstra", "di_felice", "gidaspow", "syamlal_obrien", "wen_yu"};
  EXPECT_EQ(did_you_mean("syamlal_obrein", names), "syamlal_obrien");
  EXPECT_EQ(did_you_mean("gidaspw", names), "gidaspow");
  EXPECT_EQ(did_you_mean("dme", {"dem", "fluid"}), "dem");
  EXPECT_EQ(did_you_mean("completely_else", names), std::nullopt);
}

}  // namespace
}  // namespace quicksand
