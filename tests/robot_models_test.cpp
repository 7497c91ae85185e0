// The three robot models as data: each profile loads and validates, FK∘IK is the identity on random
// reachable points of each, the Metal's frame refuses y < 0, and bad workcells are named.
#include <gtest/gtest.h>

#include <random>

#include "io/json_fields.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "kinematics/workcell_check.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

std::string profile_path(const std::string& name) { return testing::data_dir() + "/robots/" + name + ".json"; }

std::string workcell_error(const nlohmann::json& j) {
  try {
    validate_workcell(robot_profile_from_json(j));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

class RobotModels : public ::testing::TestWithParam<std::string> {};

TEST_P(RobotModels, LoadsAndForwardOfInverseIsIdentity) {
  const RobotProfile p = load_robot_profile(profile_path(GetParam()));
  const UarmKinematics arm(p);
  const Workcell cell(p);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm()), h(0, p.pen_lift_mm);
  for (int i = 0; i < 5000; ++i) {
    const Vec3 target = cell.paper_to_robot(Vec2(u(rng), v(rng)), h(rng));
    JointAngles q;
    ASSERT_EQ(arm.solve(target, q), LimitViolation::None) << target.transpose();
    ASSERT_LT((arm.forward(q) - target).norm(), 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Profiles, RobotModels,
                         ::testing::Values("uarm_swift_pro_v4", "uarm_swift_pro_v3", "uarm_metal"));

TEST(RobotModels, EachModelHasItsOwnConstants) {
  const RobotProfile v3 = load_robot_profile(profile_path("uarm_swift_pro_v3"));
  EXPECT_DOUBLE_EQ(v3.geometry.tool_height_mm, 74.43);
  EXPECT_DOUBLE_EQ(v3.limits.lower_arm[0], 0.0);
  EXPECT_DOUBLE_EQ(v3.limits.upper_arm[0], 0.0);
  EXPECT_EQ(v3.gcode.dialect, GcodeDialect::UarmSwiftPro3);
  const RobotProfile metal = load_robot_profile(profile_path("uarm_metal"));
  EXPECT_DOUBLE_EQ(metal.geometry.lower_arm_mm, 148.25);
  EXPECT_DOUBLE_EQ(metal.geometry.upper_arm_mm, 160.2);
  EXPECT_DOUBLE_EQ(metal.geometry.shoulder_height_mm, 107.45);
  EXPECT_DOUBLE_EQ(metal.geometry.base_to_shoulder_mm, 21.17);
  EXPECT_DOUBLE_EQ(metal.geometry.tool_front_mm, 25.0);
  EXPECT_DOUBLE_EQ(metal.limits.elbow_interior[0], 30.0);
  ASSERT_TRUE(metal.limits.min_y_mm.has_value());
}

TEST(RobotModels, TheMetalFrameRefusesNegativeY) {
  const RobotProfile metal = load_robot_profile(profile_path("uarm_metal"));
  const UarmKinematics arm(metal);
  JointAngles q;
  EXPECT_EQ(arm.solve(Vec3(180, 20, 20), q), LimitViolation::None);
  EXPECT_EQ(arm.solve(Vec3(180, -20, 20), q), LimitViolation::Frame);
  const RobotProfile v4 = load_robot_profile(profile_path("uarm_swift_pro_v4"));
  EXPECT_EQ(UarmKinematics(v4).solve(Vec3(200, -20, 20), q), LimitViolation::None);
}

TEST(RobotModels, BadWorkcellsAreNamed) {
  const nlohmann::json base = read_json_file(profile_path("uarm_swift_pro_v4"));
  EXPECT_EQ(workcell_error(base), "");
  nlohmann::json far = base;
  far["paper"]["x_mm"] = {250.0, 410.0};
  EXPECT_NE(workcell_error(far).find("paper corner top-left"), std::string::npos) << workcell_error(far);
  nlohmann::json side = base;
  side["paper"]["y_mm"] = {-80.0, 330.0};
  EXPECT_NE(workcell_error(side).find("paper corner"), std::string::npos) << workcell_error(side);
  nlohmann::json pot = base;
  pot["obstacles"] = {{{"name", "ink pot"},
                       {"shape", "cylinder"},
                       {"centre_mm", {200.0, 0.0}},
                       {"radius_mm", 20.0},
                       {"z_mm", {0.0, 40.0}}}};
  EXPECT_NE(workcell_error(pot).find("obstacle 'ink pot' covers the paper"), std::string::npos) << workcell_error(pot);
  nlohmann::json clamp = base;
  clamp["obstacles"] = {
      {{"name", "clamp"}, {"shape", "box"}, {"min_mm", {270.0, 60.0, 0.0}}, {"max_mm", {300.0, 90.0, 10.0}}}};
  EXPECT_EQ(workcell_error(clamp), "") << "a clamp at the paper's corner is allowed";
  nlohmann::json beside = pot;
  beside["obstacles"][0]["centre_mm"] = {200.0, 120.0};
  EXPECT_EQ(workcell_error(beside), "");
  nlohmann::json bad = base;
  bad["firmware"] = "9.x";
  try {
    robot_profile_from_json(bad);
    ADD_FAILURE() << "unknown firmware accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'firmware'"), std::string::npos) << e.what();
  }
  nlohmann::json box = base;
  box["obstacles"] = {{{"name", "clamp"}, {"shape", "box"}, {"min_mm", {0.0, 0.0, 0.0}}, {"max_mm", {10.0, 0.0, 5.0}}}};
  try {
    robot_profile_from_json(box);
    ADD_FAILURE() << "flat box accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles[0].max_mm"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aisketch
