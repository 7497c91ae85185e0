// robot/firmware_time_bound: never above what the firmware takes (its planner without the CPU, as
// the estimator models it within 0.25% of fwsim), and exact on its parts by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_time_bound.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

TEST(FirmwareTimeBound, OneStraightStrokeIsItsLengthAtTheCapAndTheTwoHomeMovesNearlyAsRun) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const Workcell cell(profile);
  std::vector<Stroke> strokes(1);
  strokes[0].points = {{20, 30}, {20, 110}};
  const Plan plan = order_greedy(strokes, cell.home_on_paper());
  Trajectory t = time_plan_optimal(plan, profile);
  ASSERT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
  const std::string gcode = trajectory_to_gcode(t, profile);
  const FirmwareTimeBound b = firmware_time_bound(plan, gcode, profile);
  EXPECT_NEAR(b.pen_down_mm, 80.0, 0.02);
  // A straight line: at the cap all along but where its pieces turn (the joints' path bends a little).
  const double at_cap = 80.0 / profile.motion.draw_speed_mm_s.value;
  EXPECT_GE(b.pen_down_s, at_cap * (1 - 1e-3));
  EXPECT_LE(b.pen_down_s, at_cap * 1.02);
  EXPECT_EQ(b.drawn_runs, 1);
  EXPECT_EQ(b.ends_matched, 2);
  EXPECT_EQ(b.pen_up_method, "exact") << plan.strokes.size() << " " << plan.strokes[0].points.size();
  // Out from home and back, as the board runs them at most (the file's hops may cross higher).
  const FirmwareEstimate e = estimate_firmware_time(gcode, profile, FirmwareModel{});
  const double pen_up_run = e.total_s - e.pen_down_s;
  EXPECT_LE(b.pen_up_s, pen_up_run);
  EXPECT_GE(b.pen_up_s, 0.7 * pen_up_run);
}

// On flat paper and on paper tilted as calibrate may measure it (the pen-down lines then change
// height along the paper).
class FirmwareTimeBoundOnPaper : public ::testing::TestWithParam<bool> {};

TEST_P(FirmwareTimeBoundOnPaper, NeverAboveTheFirmwaresTimeOnRandomDrawings) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  if (GetParam()) profile.paper.slope_x = 0.02, profile.paper.slope_y = -0.01;
  const Workcell cell(profile);
  std::mt19937 rng(GetParam() ? 8 : 7);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm());
  FirmwareModel ideal;
  const int trials = 25;
  double ratio_sum = 0;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Stroke> strokes(1 + rng() % 20);
    double length = 0;
    for (Stroke& s : strokes) {
      const int n = 2 + int(rng() % 6);
      for (int i = 0; i < n; ++i) s.points.emplace_back(u(rng), v(rng));
      for (std::size_t i = 1; i < s.points.size(); ++i) length += (s.points[i] - s.points[i - 1]).norm();
    }
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    Trajectory t = time_plan_optimal(plan, profile);
    ASSERT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
    const std::string gcode = trajectory_to_gcode(t, profile);
    const FirmwareTimeBound b = firmware_time_bound(plan, gcode, profile);
    const FirmwareEstimate e = estimate_firmware_time(gcode, profile, ideal);
    ASSERT_TRUE(e.errors.empty()) << trial;
    EXPECT_LE(b.total_s(), e.total_s) << trial;
    EXPECT_EQ(b.ends_matched, 2 * int(strokes.size())) << "every stroke end is a run end of the file, trial " << trial;
    EXPECT_LE(b.pen_down_s, e.pen_down_s * 1.0001) << trial;
    EXPECT_LE(b.pen_down_mm, length + 1e-6) << "blended corners only shorten the path, trial " << trial;
    EXPECT_GT(b.pen_down_mm, 0.95 * length) << trial;
    EXPECT_GT(b.pen_up_s, 0.0);
    ratio_sum += e.total_s / b.total_s();
  }
  // Tight as well as valid: greedy orders of random lines run close above it.
  EXPECT_LT(ratio_sum / trials, 1.25) << "mean firmware time over the bound";
}

INSTANTIATE_TEST_SUITE_P(FlatAndTilted, FirmwareTimeBoundOnPaper, ::testing::Bool());

}  // namespace
}  // namespace aisketch
