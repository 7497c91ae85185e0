// Time-optimal pen-down timing: blended corners stay within their deviation, the reachability pass
// agrees with the Ipopt NLP within 1% and neither breaks a constraint, and whole random plans keep
// joint speed, joint acceleration and the drawing-speed cap on the samples they produce.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/workcell.hpp"
#include "solvers/corner_blending.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/move_cost.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/topp/ipopt_reference.hpp"
#include "solvers/topp/joint_path.hpp"
#include "solvers/topp/reachability_solver.hpp"
#include "solvers/trapezoid_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = 1e300;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], b = line[i], d = b - a;
    const double t = std::clamp((p - a).dot(d) / std::max(1e-18, d.squaredNorm()), 0.0, 1.0);
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

std::vector<Vec2> random_polyline(std::mt19937& rng, int vertices, double step) {
  std::uniform_real_distribution<double> u(40, 120), turn(-1.6, 1.6), len(0.2 * step, step);
  std::vector<Vec2> pts{Vec2(u(rng), u(rng))};
  double heading = turn(rng) * 2;
  for (int i = 1; i < vertices; ++i) {
    heading += turn(rng);
    pts.push_back(pts.back() + len(rng) * Vec2(std::cos(heading), std::sin(heading)));
  }
  return pts;
}

// Checks the profile against every row with s̈ recomputed from consecutive ṡ² (the dynamics).
bool within_rows(const PhaseConstraints& c, const PhaseProfile& p, double tol) {
  for (std::size_t i = 0; i + 1 < c.s.size(); ++i) {
    if (p.x[i] > c.x_max[i] * (1 + tol) + tol) return false;
    const double u = (p.x[i + 1] - p.x[i]) / (2 * (c.s[i + 1] - c.s[i]));
    for (const PhaseRow& r : c.rows[i]) {
      const double v = r.a * u + r.b * p.x[i];
      if (v < r.lo - tol * std::abs(r.lo) - tol || v > r.hi + tol * std::abs(r.hi) + tol) return false;
    }
  }
  return true;
}

class OptimalTiming : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
  Workcell cell{profile};
  UarmKinematics kin{profile};

  // Drawing speed, joint speed and joint acceleration (by finite differences, as the safety check
  // computes them) on every run of three pen-down samples.
  void expect_draw_samples_within_limits(const Trajectory& traj, const std::string& what) const {
    const double v_joint = profile.motion.joint_speed_deg_s.value, a_joint = profile.motion.joint_accel_deg_s2.value;
    const auto& S = traj.samples;
    for (std::size_t i = 2; i < S.size(); ++i) {
      if (S[i].phase != MotionPhase::Draw || S[i - 1].phase != MotionPhase::Draw || S[i - 2].phase != MotionPhase::Draw)
        continue;
      const double h1 = S[i - 1].t - S[i - 2].t, h2 = S[i].t - S[i - 1].t;
      ASSERT_GT(h1, 0) << what;
      ASSERT_GT(h2, 0) << what;
      EXPECT_LE((S[i].tool_mm - S[i - 1].tool_mm).norm() / h2, profile.motion.draw_speed_mm_s.value * 1.01)
          << what << " sample " << i;
      for (int j = 0; j < 3; ++j) {
        const double w1 = (S[i - 1].joints_deg[j] - S[i - 2].joints_deg[j]) / h1,
                     w2 = (S[i].joints_deg[j] - S[i - 1].joints_deg[j]) / h2;
        EXPECT_LE(std::abs(w2), v_joint) << what << " sample " << i << " joint " << j;
        ASSERT_LE(std::abs(w2 - w1) / (0.5 * (h1 + h2)), a_joint) << what << " sample " << i << " joint " << j;
      }
    }
  }
};

TEST_F(OptimalTiming, BlendedCornersStayWithinTheirDeviation) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const auto line = random_polyline(rng, 2 + trial % 12, 8.0);
    const double dev = trial % 2 ? 0.1 : 0.02;
    const SampledPath path = blend_and_sample(line, dev, 0.25);
    ASSERT_GE(path.p.size(), 2u);
    EXPECT_LT((path.p.front() - line.front()).norm(), 1e-12);
    EXPECT_LT((path.p.back() - line.back()).norm(), 1e-9);
    double poly = 0;
    for (std::size_t i = 1; i < line.size(); ++i) poly += (line[i] - line[i - 1]).norm();
    EXPECT_LE(path.length(), poly + 1e-9);
    std::vector<Vec2> chords;  // the knots joined by straight lines, as firmware 4.x draws them
    for (std::size_t i = 0; i < path.p.size(); ++i) {
      EXPECT_LE(distance_to_polyline(path.p[i], line), dev + 1e-9);
      if (path.knot[i]) chords.push_back(path.p[i]);
      if (i > 0) {
        EXPECT_GT(path.s[i], path.s[i - 1]);
        EXPECT_LE((path.p[i] - path.p[i - 1]).norm(), path.s[i] - path.s[i - 1] + 1e-9);
      }
    }
    for (std::size_t i = 1; i < chords.size(); ++i)
      for (int k = 1; k < 20; ++k)
        EXPECT_LE(distance_to_polyline(chords[i - 1] + (chords[i] - chords[i - 1]) * (k / 20.0), line), dev + 1e-9)
            << trial;
    for (const Vec2& corner : line) {
      EXPECT_LE(distance_to_polyline(corner, path.p), dev + 1e-9) << "a corner cut too far, trial " << trial;
      EXPECT_LE(distance_to_polyline(corner, chords), dev + 1e-9) << "a chord cuts a corner too far, trial " << trial;
    }
  }
}

TEST_F(OptimalTiming, ReachabilityPassAgreesWithIpoptWithinOnePercent) {
  std::mt19937 rng(32);
  JointMotionLimits lim;
  lim.speed_deg_s = profile.motion.joint_speed_deg_s.value;
  lim.accel_deg_s2 = profile.motion.joint_accel_deg_s2.value;
  lim.path_speed_mm_s = profile.motion.draw_speed_mm_s.value;
  double worst = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const SampledPath path = blend_and_sample(random_polyline(rng, 3 + trial % 6, 10.0), 0.1, 0.5);
    const PhaseConstraints c = joint_phase_constraints(joint_path(path, cell, kin), lim);
    const PhaseProfile fast = solve_reachability(c);
    const PhaseProfile ref = solve_topp_with_ipopt(c);
    EXPECT_TRUE(within_rows(c, fast, 1e-6)) << trial;
    EXPECT_TRUE(within_rows(c, ref, 1e-4)) << trial;
    // Never more than 1% slower than the NLP optimum; where it is faster (Ipopt stops at its own
    // tolerance), the rows above have just shown it feasible.
    const double rel = (fast.duration() - ref.duration()) / ref.duration();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 0.01) << "trial " << trial << ": fast " << fast.duration() << " s, Ipopt " << ref.duration() << " s";
  }
  std::cout << "largest excess over Ipopt: " << worst << "\n";
}

TEST_F(OptimalTiming, StraightStrokeRunsAtTheSpeedCap) {
  const SampledPath path = blend_and_sample({Vec2(20, 80), Vec2(140, 80)}, 0.1, 0.5);
  JointMotionLimits lim;
  lim.path_speed_mm_s = 50;
  const PhaseProfile p = solve_reachability(joint_phase_constraints(joint_path(path, cell, kin), lim));
  EXPECT_GT(p.duration(), 120.0 / 50.0);
  EXPECT_LT(p.duration(), 120.0 / 50.0 + 0.2);
}

TEST_F(OptimalTiming, RandomPlansKeepEveryLimitOnTheirSamples) {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Stroke> strokes(5);
    for (auto& s : strokes) s.points = random_polyline(rng, 2 + trial % 10, 6.0);
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    Trajectory fast = time_plan_optimal(plan, profile);
    ASSERT_TRUE(solve_joint_angles(fast, kin).empty());
    Trajectory slow = time_plan_trapezoidal(plan, profile);
    solve_joint_angles(slow, kin);
    EXPECT_LT(fast.phase_times().draw, slow.phase_times().draw);
    expect_draw_samples_within_limits(fast, "trial " + std::to_string(trial));
  }
}

// --corner-deviation 0: no corner is blended, so the arm stops at every corner, and every limit
// still holds (the command line allows 0).
TEST_F(OptimalTiming, ZeroCornerDeviationStopsAtEveryCornerWithinTheLimits) {
  std::mt19937 rng(37);
  OptimalTimingOptions o;
  o.max_corner_deviation_mm = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Stroke> strokes(4);
    for (auto& s : strokes) s.points = random_polyline(rng, 3 + trial % 8, 6.0);
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    Trajectory traj = time_plan_optimal(plan, profile, o);
    ASSERT_TRUE(solve_joint_angles(traj, kin).empty());
    expect_draw_samples_within_limits(traj, "trial " + std::to_string(trial));
  }
}

// Strokes that double back on themselves, with the turning point repeated (A, B, B, A): the arm must
// stop at every cusp, so no sample may show the jump in joint velocity a pass through it would need.
TEST_F(OptimalTiming, CuspsWithRepeatedPointsStillStopTheArm) {
  std::mt19937 rng(35);
  std::uniform_int_distribution<int> copies(1, 3);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Stroke> strokes(3);
    for (auto& s : strokes) {
      const auto out = random_polyline(rng, 2 + trial % 6, 3.0);
      for (std::size_t i = 0; i < out.size(); ++i)
        for (int c = i + 1 == out.size() ? copies(rng) : 1; c > 0; --c) s.points.push_back(out[i]);
      for (auto it = out.rbegin() + 1; it != out.rend(); ++it) s.points.push_back(*it);
    }
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    Trajectory traj = time_plan_optimal(plan, profile);
    ASSERT_TRUE(solve_joint_angles(traj, kin).empty());
    expect_draw_samples_within_limits(traj, "trial " + std::to_string(trial));
  }
}

TEST_F(OptimalTiming, PenUpMovesTakeTheOrderingsMoveTimeAndStayClear) {
  std::mt19937 rng(34);
  const PenUpTimeCost cost(profile);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Stroke> strokes(2);
    for (auto& s : strokes) s.points = random_polyline(rng, 3, 10.0);
    Plan plan;
    plan.strokes = strokes;
    plan.home_mm = cell.home_on_paper();
    plan.steps = {{0, false, 0}, {1, false, 0}};
    Trajectory traj = time_plan_optimal(plan, profile);
    ASSERT_TRUE(solve_joint_angles(traj, kin).empty());
    const auto& S = traj.samples;
    // The move runs from the last pen-down sample of stroke 0 to the first pen-down sample of stroke 1.
    std::size_t end0 = 0, start1 = 0;
    for (std::size_t i = 1; i < S.size(); ++i) {
      if (S[i - 1].phase == MotionPhase::Draw && S[i].phase != MotionPhase::Draw && end0 == 0) end0 = i - 1;
      if (end0 && i > end0 + 1 && S[i].pen_down && !S[i - 1].pen_down) {
        start1 = i;
        break;
      }
    }
    ASSERT_GT(start1, end0);
    const Vec2 a = cell.robot_to_paper(S[end0].tool_mm), b = cell.robot_to_paper(S[start1].tool_mm);
    // The move takes the ordering's move time, slowed down uniformly only where the lift and the
    // sideways move together would ask more than a joint's acceleration cap.
    const double took = S[start1].t - S[end0].t;
    EXPECT_GE(took, cost(a, b) - 1e-9);
    EXPECT_LE(took, 2.0 * cost(a, b)) << "runaway slow-down";
    for (std::size_t i = end0 + 2; i <= start1; ++i) {
      const double h1 = S[i - 1].t - S[i - 2].t, h2 = S[i].t - S[i - 1].t;
      for (int j = 0; j < 3; ++j) {
        const double w1 = (S[i - 1].joints_deg[j] - S[i - 2].joints_deg[j]) / h1,
                     w2 = (S[i].joints_deg[j] - S[i - 1].joints_deg[j]) / h2;
        EXPECT_LE(std::abs(w2 - w1) / (0.5 * (h1 + h2)), profile.motion.joint_accel_deg_s2.value * (1 + 1e-9));
      }
    }
    for (std::size_t i = end0 + 1; i < start1; ++i) {
      const bool moved_sideways = (cell.robot_to_paper(S[i].tool_mm) - a).norm() > 1e-9 &&
                                  (cell.robot_to_paper(S[i].tool_mm) - b).norm() > 1e-9;
      if (moved_sideways) {
        EXPECT_GE(S[i].tool_mm.z(), profile.paper.z_mm + profile.pen_clearance_mm - 1e-9)
            << "trial " << trial << " sample " << i;
      }
      EXPECT_FALSE(S[i].pen_down);
    }
  }
}

}  // namespace
}  // namespace aisketch
