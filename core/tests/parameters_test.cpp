#include "quicksand/parameters.hpp"

#include <gtest/gtest.h>

#include "quicksand/errors.hpp"

namespace quicksand {
namespace {

using nlohmann::json;

TEST(Parameters, RecordsWhatWasReadAndReportsTheRest) {
  Parameters p(json{{"a", 1.5}, {"b", "x"}, {"c", {{"d", 1}, {"e", 2}}}, {"f", true}});
  EXPECT_EQ(p.number("a"), 1.5);
  Parameters c = p.object("c");
  EXPECT_EQ(c.integer("d"), 1);
  EXPECT_EQ(p.unread(), (std::vector<std::string>{"/b", "/c/e", "/f"}));
  EXPECT_EQ(c.unread(), (std::vector<std::string>{"/c/e"}));
  EXPECT_EQ(c.pointer(), "/c");
}

TEST(Parameters, RawReadCountsTheWholeSubtree) {
  Parameters p(json{{"v", {{"x", 1}, {"y", 2}}}});
  (void)p.raw("v");
  EXPECT_TRUE(p.unread().empty());
}

TEST(Parameters, MissingKeyAndWrongLengthAreParameterErrors) {
  Parameters p(json{{"v", {1.0, 2.0}}});
  try {
    (void)p.number("w");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.diagnostic().pointer, "/w");
  }
  EXPECT_THROW((void)p.numbers("v", 3), ParameterError);
  EXPECT_EQ(p.numbers("v", 2), (std::vector<double>{1.0, 2.0}));
}

}  // namespace
}  // namespace quicksand
