// The station's request-body readers: an upload's time_budget field on hand-made and random texts
// (the accepted values are exactly full detail and the documented range; every refusal names the
// field), and a choice's candidate number.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/station/request_bodies.hpp"

namespace aisketch {
namespace {

TEST(RequestBodies, TheTimeBudgetFieldIsFullDetailOrSecondsInTheDocumentedRange) {
  EXPECT_EQ(time_budget_from_field("full"), 0.0);
  EXPECT_EQ(time_budget_from_field("0"), 0.0);
  EXPECT_EQ(time_budget_from_field("45"), 45.0);
  EXPECT_EQ(time_budget_from_field("60.5"), 60.5);
  EXPECT_EQ(time_budget_from_field("5"), kMinTimeBudgetS);
  EXPECT_EQ(time_budget_from_field("3600"), kMaxTimeBudgetS);
  for (const std::string& bad :
       std::vector<std::string>{"", "Full", "abc", "4.9", "-5", "3600.1", "1e9", "nan", "inf", "-inf", "45s", " 45",
                                "45 ", "0x2d", "99999999999999999", std::string("45\0", 3)}) {
    try {
      (void)time_budget_from_field(bad);
      ADD_FAILURE() << "'" << bad << "' was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("time_budget must be"), std::string::npos) << e.what();
    }
  }
  // Random texts from the characters a number is written with: accepted only as documented.
  std::mt19937 rng(5);
  const std::string alphabet = "0123456789.-+eEx full";
  for (int trial = 0; trial < 5000; ++trial) {
    std::string text;
    for (int k = std::uniform_int_distribution<int>(0, 8)(rng); k > 0; --k)
      text += alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)];
    try {
      const double b = time_budget_from_field(text);
      EXPECT_TRUE(b == 0 || (b >= kMinTimeBudgetS && b <= kMaxTimeBudgetS)) << "'" << text << "' gave " << b;
    } catch (const std::invalid_argument&) {
    }
  }
}

TEST(RequestBodies, AChoiceIsThePortraitsNumber) {
  EXPECT_EQ(choice_from_body(R"({"candidate": 2})", ""), 2);
  EXPECT_EQ(choice_from_body("", "3"), 3);
  EXPECT_THROW(choice_from_body(R"({"candidate": -1})", ""), std::invalid_argument);
  EXPECT_THROW(choice_from_body(R"({"candidate": "2"})", ""), std::invalid_argument);
  EXPECT_THROW(choice_from_body("", "2x"), std::invalid_argument);
  EXPECT_THROW(choice_from_body("{not json", ""), std::invalid_argument);
}

}  // namespace
}  // namespace aisketch
