// The named pens (data/pens.json): the shipped catalog loads and every pen plans at its width; --pen
// and --pen-width together, an unknown pen and malformed catalogs are refused naming what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "apps/pipeline/pen_catalog.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "core/input_error.hpp"
#include "io/json_fields.hpp"
#include "support/test_paths.hpp"

namespace aisketch {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(PenCatalog, TheShippedPensLoadAndEachPlansAtItsWidth) {
  const std::vector<NamedPen> pens = load_pen_catalog(testing::data_dir() + "/pens.json");
  ASSERT_GE(pens.size(), 4u);
  for (const char* name : {"fineliner", "pen", "marker", "brush"}) EXPECT_NO_THROW(find_pen(pens, name)) << name;
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  EXPECT_DOUBLE_EQ(find_pen(pens, "marker").width_mm, profile.pen_width_mm) << "the marker is the profile's own pen";
  for (const NamedPen& pen : pens) {
    PlanFlags flags;
    flags.pen = pen.name;
    EXPECT_NEAR(plan_options_from(flags, "in.png").profile.pen_width_mm, pen.width_mm, 1e-6) << pen.name;
    PlanFlags set;
    apply_setting(set, "pen=" + pen.name);
    EXPECT_NEAR(plan_options_from(set, "in.png").profile.pen_width_mm, pen.width_mm, 1e-6) << pen.name;
    EXPECT_FALSE(pen.description.empty()) << pen.name;
  }
}

TEST(PenCatalog, UnknownPensAndTwoPensAreRefusedByName) {
  PlanFlags flags;
  flags.pen = "crayon";
  const std::string unknown = message_of([&] { plan_options_from(flags, "in.png"); });
  EXPECT_NE(unknown.find("'crayon'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("fineliner"), std::string::npos) << unknown;
  EXPECT_THROW(plan_options_from(flags, "in.png"), InputError);
  flags.pen = "fineliner";
  flags.pen_width_mm = 0.8;
  const std::string both = message_of([&] { plan_options_from(flags, "in.png"); });
  EXPECT_NE(both.find("two pens"), std::string::npos) << both;
}

TEST(PenCatalog, MalformedCatalogsNameTheBadField) {
  const testing::ScratchDir dir("pens");
  const std::string path = (dir.path() / "pens.json").string();
  const auto with = [&](const std::string& text) {
    std::ofstream(path) << text;
    return message_of([&] { load_pen_catalog(path); });
  };
  EXPECT_NE(with(R"({"pens": []})").find("pens: must be a non-empty array"), std::string::npos);
  EXPECT_NE(with(R"({"about": "no pens"})").find("pens: missing"), std::string::npos);
  EXPECT_NE(with(R"({"pens": [{"name": "a", "width_mm": 1}, {"name": "b", "width_mm": 9}]})").find("pens[1].width_mm"),
            std::string::npos);
  EXPECT_NE(with(R"({"pens": [{"width_mm": 1}]})").find("pens[0].name"), std::string::npos);
  EXPECT_NE(with(R"({"pens": [{"name": "Big Pen", "width_mm": 1}]})").find("pens[0].name"), std::string::npos);
  EXPECT_NE(with(R"({"pens": [{"name": "a", "width_mm": 1}, {"name": "a", "width_mm": 2}]})").find("named twice"),
            std::string::npos);
  EXPECT_NE(with("{ not json").find(path), std::string::npos);
  EXPECT_THROW(load_pen_catalog(path), ConfigError);
  // Every failure names the file.
  EXPECT_NE(with(R"({"pens": [{"name": "a", "width_mm": "wide"}]})").find(path), std::string::npos);
}

}  // namespace
}  // namespace aisketch
