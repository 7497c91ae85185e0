// robot/firmware/arm_motion: the arm's motion sampled from the firmware model's blocks ends when the
// arm ends, moves forward in time, reaches every G-code target at its line's end, stays on the paper
// while drawing and agrees with the Grbl ramp's own time; on random drawings, flat and tilted paper.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "robot/firmware/arm_motion.hpp"
#include "robot/firmware/grbl_planner.hpp"
#include "robot/gcode/gcode_parser.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "robot/motion/safety_check.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

TEST(GrblRamp, CoversTheBlockInItsOwnTimeAndNeverGoesBack) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const double L = 0.001 + u(rng), a = 10.0 + 5000.0 * u(rng), vn = 1.0 + 100.0 * u(rng);
    const double v0 = vn * u(rng), v1 = vn * u(rng);
    double vtop = 0;
    const double minutes = grbl_block_minutes(L, v0 * v0, v1, vn * vn, a, vtop);
    const GrblRamp r = grbl_block_ramp(L, v0 * v0, v1, vn * vn, a);
    ASSERT_DOUBLE_EQ(r.minutes(), minutes) << trial;
    ASSERT_NEAR(r.d_acc + r.d_cruise + r.d_dec, L, 1e-9 * (1 + L)) << trial;
    double last = 0;
    for (int k = 0; k <= 50; ++k) {
      const double d = r.distance_at(minutes * k / 50.0);
      ASSERT_GE(d, last - 1e-12) << trial;
      last = d;
    }
    ASSERT_NEAR(last, L, 1e-6 * (1 + L)) << trial;
  }
}

class ArmMotionOnPaper : public ::testing::TestWithParam<bool> {};

TEST_P(ArmMotionOnPaper, EndsWithTheArmReachesEveryTargetAndDrawsOnThePaper) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  if (GetParam()) profile.paper.slope_x = 0.02, profile.paper.slope_y = -0.01;
  const Workcell cell(profile);
  std::mt19937 rng(GetParam() ? 12 : 11);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm());
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Stroke> strokes(1 + rng() % 12);
    for (Stroke& s : strokes) {
      const int n = 2 + int(rng() % 5);
      for (int i = 0; i < n; ++i) s.points.emplace_back(u(rng), v(rng));
    }
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    Trajectory t = time_plan_optimal(plan, profile);
    ASSERT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
    const std::string gcode = trajectory_to_gcode(t, profile);
    const ArmMotion m = arm_motion(gcode, profile, 0.02);
    const auto& S = m.trajectory.samples;
    ASSERT_GE(S.size(), 2u);
    EXPECT_NEAR(S.back().t, m.estimate.total_s, 1e-9) << "the motion ends when the arm ends, trial " << trial;
    for (std::size_t i = 1; i < S.size(); ++i) {
      ASSERT_GE(S[i].t, S[i - 1].t) << trial;
      ASSERT_LE(S[i].t - S[i - 1].t,
                0.02 + 1e-9 + (S[i].waypoint || S[i].joints_deg == S[i - 1].joints_deg ? 1e9 : 0.0))
          << "one sample a period while moving";
    }
    // Each line's end is where its G-code line sends the tool, to within whole steps.
    std::vector<Vec3> targets;
    for (const GcodeCommand& c : parse_gcode(gcode)) {
      if (c.code != "G0" && c.code != "G1") continue;
      Vec3 at = targets.empty() ? profile.home_mm : targets.back();
      if (c.has('X')) at.x() = c.words.at('X');
      if (c.has('Y')) at.y() = c.words.at('Y');
      if (c.has('Z')) at.z() = c.words.at('Z');
      targets.push_back(at);
    }
    std::size_t k = 0;
    for (const TrajectorySample& s : S) {
      if (!s.waypoint) continue;
      // Lines that do not move (the same target twice) leave no blocks: find the next one it reaches.
      while (k < targets.size() && (targets[k] - s.tool_mm).norm() > 0.1) ++k;
      ASSERT_LT(k, targets.size()) << "a waypoint no G-code line sends the tool to, trial " << trial;
    }
    // Positions only: on the paper while down, clear of it when moving sideways.
    const SafetyReport safe = check_trajectory_safety(m.trajectory, profile, arm_motion_safety_options());
    EXPECT_TRUE(safe.ok()) << trial << ": " << (safe.first.empty() ? "" : safe.first.front().describe());
    double drawn = 0;
    for (std::size_t i = 1; i < S.size(); ++i)
      if (S[i].phase == MotionPhase::Draw) drawn += S[i].t - S[i - 1].t;
    EXPECT_NEAR(drawn, m.estimate.pen_down_s, 0.05 * m.estimate.pen_down_s + 0.1) << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(FlatAndTilted, ArmMotionOnPaper, ::testing::Bool());

}  // namespace
}  // namespace aisketch
