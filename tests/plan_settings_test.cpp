// apps/pipeline/plan_settings: the table of planner settings, as a command table (vpype's way): every
// row's key is its flag's name, its range holds the field's default, `--set` takes each number at both
// ends of its range and refuses just past them, the aliases set the same field, the flags and
// `--set` agree, and an unknown key names the known ones.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <CLI/CLI.hpp>

#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_settings.hpp"
#include "core/input_error.hpp"
#include "planning/stroke_cleanup.hpp"

namespace aisketch {
namespace {

std::string key_of_flag(const std::string& flag) {
  std::string k = flag.substr(2);
  for (char& c : k)
    if (c == '-') c = '_';
  return k;
}

double number_of(const PlanFlags& f, const PlanSetting::Field& field) {
  return std::visit(
      [&](auto member) -> double {
        using T = std::decay_t<decltype(f.*member)>;
        if constexpr (std::is_arithmetic_v<T>)
          return double(f.*member);
        else
          return NAN;
      },
      field);
}

// A mode or a text: no range.
bool is_text(const PlanSetting& s) {
  return std::visit([](auto member) { return !std::is_arithmetic_v<std::decay_t<decltype(PlanFlags{}.*member)>>; },
                    s.field);
}

// The field's value as a name: the mode's or the text itself.
std::string name_of(const PlanFlags& f, const PlanSetting::Field& field) {
  return std::visit(
      [&](auto member) -> std::string {
        using T = std::decay_t<decltype(f.*member)>;
        if constexpr (std::is_enum_v<T>)
          return to_string(f.*member);
        else if constexpr (std::is_same_v<T, std::string>)
          return f.*member;
        else
          return "";
      },
      field);
}

TEST(PlanSettings, EveryKeyIsItsFlagsNameAndUniqueAndItsDefaultIsInRange) {
  std::set<std::string> keys;
  const PlanFlags defaults;
  for (const PlanSetting& s : plan_settings()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    for (const std::string& a : s.aliases) EXPECT_TRUE(keys.insert(a).second) << a;
    if (!s.flag.empty()) {
      EXPECT_EQ(key_of_flag(s.flag), s.key) << s.flag;
    }
    EXPECT_FALSE(s.help.empty()) << s.key;
    if (is_text(s)) continue;
    EXPECT_LT(s.lo, s.hi) << s.key;
    const double d = number_of(defaults, s.field);
    // Defaults that mean "not given" (the profile's pen width, no detail in mm) lie outside on purpose.
    if (!s.show_default || s.key == "detail") continue;
    EXPECT_GE(d, s.lo) << s.key;
    EXPECT_LE(d, s.hi) << s.key;
  }
}

TEST(PlanSettings, SetTakesEachNumberAtItsEndsAndRefusesPastThem) {
  for (const PlanSetting& s : plan_settings()) {
    if (is_text(s)) continue;
    for (const double v : {s.lo, s.hi}) {
      PlanFlags f;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", v);
      apply_setting(f, s.key + "=" + buf);
      EXPECT_NEAR(number_of(f, s.field), v, 1e-9 * (1 + std::abs(v))) << s.key;
      for (const std::string& a : s.aliases) {
        PlanFlags g;
        apply_setting(g, a + "=" + buf);
        EXPECT_EQ(number_of(g, s.field), number_of(f, s.field)) << a;
      }
    }
    const double span = s.hi - s.lo;
    for (const double v : {s.lo - 0.01 * span - 1, s.hi + 0.01 * span + 1}) {
      PlanFlags f;
      EXPECT_THROW(apply_setting(f, s.key + "=" + std::to_string(v)), InputError) << s.key << "=" << v;
    }
    PlanFlags f;
    EXPECT_THROW(apply_setting(f, s.key + "=many"), InputError) << s.key;
  }
}

TEST(PlanSettings, ModesAreCheckedWhenSetAndTheFlagsAgreeWithSet) {
  PlanFlags f;
  EXPECT_THROW(apply_setting(f, "order=fastest"), InputError);
  EXPECT_THROW(apply_setting(f, "extractor=magic"), InputError);
  EXPECT_THROW(apply_setting(f, "trajectory=some"), InputError);
  apply_setting(f, "order=greedy");
  EXPECT_EQ(f.order, OrderMode::Greedy);
  // The flag and the key set the same field to the same value.
  CLI::App app;
  PlanFlags by_flag;
  add_plan_flags(&app, by_flag);
  app.parse("--threshold 0.75 --corner-deviation 0.3 --order-stall 0.3", false);
  PlanFlags by_set;
  apply_setting(by_set, "threshold=0.75");
  apply_setting(by_set, "corner_deviation=0.3");
  apply_setting(by_set, "order_stall=0.3");
  EXPECT_EQ(by_flag.threshold, by_set.threshold);
  EXPECT_EQ(by_flag.corner_deviation_mm, by_set.corner_deviation_mm);
  EXPECT_EQ(by_flag.order_stall_kicks, by_set.order_stall_kicks);
  // Out of range on the command line too.
  CLI::App strict;
  PlanFlags g;
  add_plan_flags(&strict, g);
  EXPECT_THROW(strict.parse("--threshold 1.5", false), CLI::ValidationError);
}

// Every mode row takes each of its enum's names, by --set and by its flag alike, and holds it as that
// enum (its name read back is the one given); anything else is refused naming the flag.
TEST(PlanSettings, EveryModeTakesEachOfItsNamesByFlagAndBySet) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> modes = {
      {"order", {"file", "paper", "greedy", "greedy-distance+2opt", "time"}},
      {"timing", {"optimal", "trapezoid"}},
      {"extractor", {"medial", "skeleton", "fills", "thinning", "paper"}},
      {"cleanup", cleanup_mode_names()},
      {"trajectory", {"full", "waypoints", "none"}}};
  for (const auto& [key, names] : modes) {
    const PlanSetting* s = find_plan_setting(key);
    ASSERT_NE(s, nullptr) << key;
    EXPECT_TRUE(is_text(*s)) << key;
    for (const std::string& name : names) {
      PlanFlags by_set, by_flag;
      apply_setting(by_set, key + "=" + name);
      EXPECT_EQ(name_of(by_set, s->field), name) << key;
      CLI::App app;
      add_plan_flags(&app, by_flag);
      app.parse(s->flag + " " + name, false);
      EXPECT_EQ(name_of(by_flag, s->field), name) << key;
    }
    PlanFlags f;
    try {
      apply_setting(f, key + "=nonsense");
      FAIL() << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--" + key), std::string::npos) << e.what();
    }
    CLI::App app;
    add_plan_flags(&app, f);
    EXPECT_THROW(app.parse(s->flag + " nonsense", false), CLI::ValidationError) << key;
  }
}

TEST(PlanSettings, AnUnknownKeyNamesTheKnownOnes) {
  PlanFlags f;
  try {
    apply_setting(f, "colour=red");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown key 'colour'"), std::string::npos) << m;
    for (const PlanSetting& s : plan_settings()) EXPECT_NE(m.find(s.key), std::string::npos) << s.key;
    EXPECT_NE(m.find("profile.<field>"), std::string::npos);
  }
}

}  // namespace
}  // namespace aisketch
