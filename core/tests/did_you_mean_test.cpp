#include "quicksand/config/did_you_mean.hpp"

#include <gtest/gtest.h>

namespace quicksand {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook example
  EXPECT_EQ(edit_distance("syamlal_obrein", "syamlal_obrien"), 1u);  // one swap of "ei"
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // optimal string alignment: no edit of a swapped pair
  EXPECT_EQ(edit_distance("Lattice", "lattice"), 1u);  // case counts here; did_you_mean folds it
}

TEST(DidYouMean, SuggestsTheClosestLikelyMisspelling) {
  const std::vector<std::string> names = {"beetstra", "di_felice", "gidaspow", "syamlal_obrien", "wen_yu"};
  EXPECT_EQ(did_you_mean("syamlal_obrein", names), "syamlal_obrien");
  EXPECT_EQ(did_you_mean("gidaspw", names), "gidaspow");
  EXPECT_EQ(did_you_mean("dme", {"dem", "fluid"}), "dem");
  EXPECT_EQ(did_you_mean("completely_else", names), std::nullopt);
}

TEST(DidYouMean, SuggestsTheMisspelledModelNames) {
  EXPECT_EQ(did_you_mean("hertz_mindlen", {"hertz_mindlin", "linear_spring_dashpot", "none"}), "hertz_mindlin");
  EXPECT_EQ(did_you_mean("darcy_compresible", {"darcy_compressible", "none", "vans_incompressible"}),
            "darcy_compressible");
  EXPECT_EQ(did_you_mean("fiel", {"file"}), "file");  // a swap is one edit
  EXPECT_EQ(did_you_mean("glas", {"glass"}), "glass");
}

TEST(DidYouMean, IgnoresCase) {
  EXPECT_EQ(did_you_mean("Hertz_Mindlin", {"hertz_mindlin", "none"}), "hertz_mindlin");
  EXPECT_EQ(did_you_mean("LATTICE", {"csv", "lattice", "list"}), "lattice");
  EXPECT_EQ(did_you_mean("Bar", {"auto", "bar", "log", "none"}), "bar");
}

TEST(DidYouMean, SuggestsNothingBelowTheThreshold) {
  // "rong": 4 letters allow 1 edit; "none" is 2 away, "ramp" 3, "long" would be 1.
  EXPECT_EQ(did_you_mean("rong", {"none", "ramp", "step", "constant"}), std::nullopt);
  EXPECT_EQ(did_you_mean("rong", {"none", "long"}), "long");
  EXPECT_EQ(did_you_mean("x", {"y", "z"}), std::nullopt);  // an edit must leave something in common
  EXPECT_EQ(did_you_mean("ab", {"abc", "ba"}), "abc");
  EXPECT_EQ(did_you_mean("sinusoid", {"step", "ramp", "none"}), std::nullopt);
  EXPECT_EQ(did_you_mean("vtk_writer", {"vtk", "time_series"}), std::nullopt);  // 7 edits, 3 allowed
}

TEST(IsLikelyMisspelling, AllowsAThirdOfTheWordAndAtLeastOneEdit) {
  EXPECT_TRUE(is_likely_misspelling("lattic", "lattice"));      // 1 <= max(1, 6/3 = 2)
  EXPECT_FALSE(is_likely_misspelling("latce", "lattice"));      // 2 > max(1, 5/3 = 1)
  EXPECT_FALSE(is_likely_misspelling("ltc", "lattice"));        // 4 > 1
  EXPECT_TRUE(is_likely_misspelling("rayleigh_fractoin", "rayleigh_fraction"));
  EXPECT_FALSE(is_likely_misspelling("gravity", "density"));    // 4 > 7/3 = 2
}

}  // namespace
}  // namespace quicksand
