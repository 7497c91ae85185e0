// robot/firmware/firmware_setup: the one description of what firmware 4.10 runs a drawing with is the
// profile's, and a change to the profile reaches every reader through it: the writer (its M204 line
// and feeds), the ordering's pen-up cost, the time estimator's board and the emulator's EEPROM. Hand
// cases and random profiles.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_emulator.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/uarm_gcode.hpp"
#include "solvers/trajectory_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

class FirmwareSetupTest : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());

  // A drawn line, a pen-up move and another drawn line, as the 4.x writer writes them for p.
  static std::string two_strokes(const RobotProfile& p) {
    const Workcell cell(p);
    TrajectoryBuilder builder(p, 0.02);
    builder.start(cell.paper_to_robot(Vec2(40, 40)));
    builder.line_to(cell.paper_to_robot(Vec2(60, 45)), p.motion.draw_speed_mm_s.value, MotionPhase::Draw);
    builder.pen_up_move(cell.paper_to_robot(Vec2(90, 70)));
    builder.line_to(cell.paper_to_robot(Vec2(95, 90)), p.motion.draw_speed_mm_s.value, MotionPhase::Draw);
    return trajectory_to_uarm_gcode(builder.take(), p);
  }
};

TEST_F(FirmwareSetupTest, IsTheProfilesAndHoldsFirmware410sConstants) {
  const FirmwareSetup s = firmware_setup(profile);
  EXPECT_EQ(s.max_feed, firmware::kMaxFeed);
  EXPECT_EQ(s.joint_unit_deg, firmware::kDegPerUnit);
  EXPECT_EQ(s.junction_deviation, firmware::kJunctionDeviation);
  EXPECT_EQ(s.work_mode, profile.gcode.work_mode);
  EXPECT_EQ(s.g0_accel, profile.firmware_settings.g0_accel.value);
  EXPECT_EQ(s.board_g0_accel, profile.firmware_settings.board_g0_accel_or_fresh());
  EXPECT_EQ(s.saves_g0_accel, profile.firmware_settings.needs_save());
  EXPECT_EQ(s.pen_down_base_accel, profile.firmware_settings.pen_down_base_accel.value);
  EXPECT_EQ(s.pen_down_arm_accel, profile.firmware_settings.pen_down_arm_accel.value);
  EXPECT_EQ(s.draw_speed_mm_s, profile.motion.draw_speed_mm_s.value);
  EXPECT_EQ(s.travel_speed_mm_s, profile.motion.travel_speed_mm_s.value);
  EXPECT_EQ(s.clearance_mm, profile.pen_clearance_mm);
  EXPECT_LT(FirmwareSetup::kOnPaperMm, s.clearance_mm) << "a hop must not count as drawing";
}

TEST_F(FirmwareSetupTest, TheG0AccelerationReachesTheWriterTheCostTheEstimatorAndTheEmulator) {
  RobotProfile p = profile;
  p.firmware_settings.g0_accel.value = 3;
  // The writer saves it once, before the first move.
  const std::string gcode = two_strokes(p);
  EXPECT_NE(gcode.find("M204 A3\n"), std::string::npos) << gcode;
  // The ordering's cost runs its hops at it: as if asked for 3 on the default profile, and slower than at 5.
  const FirmwarePenUpCost cost(p), asked(profile, 3.0), at5(profile);
  const Vec2 a(40, 40), b(90, 70);
  EXPECT_EQ(cost(a, b), asked(a, b));
  EXPECT_GT(cost(a, b), at5(a, b));
  // A board that holds it already is not written to again, and the estimator's board starts from it.
  p.firmware_settings.board_g0_accel = 3.0;
  const std::string held = two_strokes(p);
  EXPECT_EQ(held.find("M204"), std::string::npos) << held;
  const FirmwareEstimate on_3 = estimate_firmware_time(held, p);
  FirmwareModel forced;
  forced.g0_accel = 3.0;
  const FirmwareEstimate asked_3 = estimate_firmware_time(held, profile, forced);
  EXPECT_EQ(on_3.total_s, asked_3.total_s);
  EXPECT_EQ(on_3.board_wear.setting_saves, 0);
  forced.g0_accel = 5.0;
  EXPECT_LT(estimate_firmware_time(held, profile, forced).total_s, on_3.total_s) << "the G0s run at the board's 3";
  // The emulated board's EEPROM holds it at power-up.
  const FirmwareEmulator emulator(p);
  EXPECT_EQ(emulator.stats().g0_accel, 3.0);
}

TEST_F(FirmwareSetupTest, OnRandomProfilesTheFileSavesExactlyWhatTheSetupSays) {
  std::mt19937 rng(40);
  std::uniform_real_distribution<double> accel(0.5, 5.0), travel(20, 120), clearance(1.0, 8.0);
  for (int i = 0; i < 16; ++i) {
    RobotProfile p = profile;
    p.firmware_settings.g0_accel.value = std::round(accel(rng) * 100) / 100;
    if (i % 3 == 1) p.firmware_settings.board_g0_accel = p.firmware_settings.g0_accel.value;
    if (i % 3 == 2) p.firmware_settings.board_g0_accel = std::round(accel(rng) * 100) / 100;
    p.motion.travel_speed_mm_s.value = travel(rng);
    p.pen_clearance_mm = clearance(rng);
    const FirmwareSetup s = firmware_setup(p);
    const std::string gcode = two_strokes(p);
    const FirmwareEstimate e = estimate_firmware_time(gcode, p);
    SCOPED_TRACE(i);
    ASSERT_TRUE(e.errors.empty());
    const bool any_g0 = gcode.find(" G0 ") != std::string::npos;
    EXPECT_EQ(e.board_wear.setting_saves, s.saves_g0_accel && any_g0 ? 1 : 0) << gcode;
    EXPECT_EQ(e.board_wear.saves_after_first_move, 0);
    if (e.board_wear.m204_count > 0) {
      EXPECT_EQ(e.board_wear.m204_min, s.g0_accel);
      EXPECT_EQ(e.board_wear.m204_max, s.g0_accel);
    }
    // The pen-up cost of the hop is positive, symmetric and grows with the clearance it lifts over.
    const FirmwarePenUpCost cost(p);
    const Vec2 a(40, 40), b(90, 70);
    EXPECT_GT(cost(a, b), 0);
    EXPECT_EQ(cost(a, b), cost(b, a));
    RobotProfile higher = p;
    higher.pen_clearance_mm += 3;
    EXPECT_GT(FirmwarePenUpCost(higher)(a, b), cost(a, b));
  }
}

}  // namespace
}  // namespace aisketch
