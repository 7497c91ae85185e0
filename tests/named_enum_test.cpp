// parse_named: every name parses to its enum value, anything else is refused with one wording that
// names the choices and the bad value, in the error type asked for.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "core/input_error.hpp"
#include "core/named_enum.hpp"

namespace aisketch {
namespace {

enum class Colour { Red, Green, Blue };
const std::vector<std::string> kColours = {"red", "green", "blue"};

TEST(NamedEnum, EveryNameParsesToItsValue) {
  for (std::size_t i = 0; i < kColours.size(); ++i)
    EXPECT_EQ(parse_named<Colour>(kColours[i], kColours, "colour"), Colour(i));
}

TEST(NamedEnum, ChoicesAreQuotedAndJoined) {
  EXPECT_EQ(quoted_choices({}), "");
  EXPECT_EQ(quoted_choices({"a"}), "'a'");
  EXPECT_EQ(quoted_choices({"a", "b"}), "'a' or 'b'");
  EXPECT_EQ(quoted_choices(kColours), "'red', 'green' or 'blue'");
}

TEST(NamedEnum, OtherNamesAreRefusedWithTheChoices) {
  try {
    parse_named<Colour>("Red", kColours, "--colour");
    FAIL() << "'Red' parsed";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--colour must be 'red', 'green' or 'blue', not 'Red'");
  }
  EXPECT_THROW(parse_named<Colour>("", kColours, "colour"), std::invalid_argument);
  EXPECT_THROW((parse_named<Colour, InputError>("purple", kColours, "colour")), InputError);
}

TEST(NamedEnum, RandomStringsParseOnlyWhenTheyAreANameAndTheMessageQuotesThem) {
  std::mt19937 rng(3);
  const std::string alphabet = "redgrnbluRE '";
  for (int trial = 0; trial < 2000; ++trial) {
    std::string s;
    for (int k = std::uniform_int_distribution<int>(0, 6)(rng); k > 0; --k)
      s += alphabet[std::size_t(rng() % alphabet.size())];
    const bool is_name = std::find(kColours.begin(), kColours.end(), s) != kColours.end();
    try {
      const Colour c = parse_named<Colour>(s, kColours, "colour");
      EXPECT_TRUE(is_name) << s;
      EXPECT_EQ(kColours[std::size_t(c)], s);
    } catch (const std::invalid_argument& e) {
      EXPECT_FALSE(is_name) << s;
      EXPECT_NE(std::string(e.what()).find("not '" + s + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aisketch
