// Trapezoid profiles and the baseline trajectory: closed-form durations, no sample faster or more
// accelerated than the caps, every plan vertex reached, and times that add up.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/workcell.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/trapezoid_profile.hpp"
#include "solvers/trapezoid_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

TEST(TrapezoidProfile, ClosedFormDurations) {
  // Short hop: triangle, 2√(d/a). Long move: d/v + v/a.
  EXPECT_NEAR(TrapezoidProfile(1.0, 50, 800).duration(), 2 * std::sqrt(1.0 / 800), 1e-12);
  EXPECT_NEAR(TrapezoidProfile(100.0, 50, 800).duration(), 100.0 / 50 + 50.0 / 800, 1e-12);
  EXPECT_DOUBLE_EQ(TrapezoidProfile(0.0, 50, 800).duration(), 0.0);
}

TEST(TrapezoidProfile, RandomProfilesRespectTheCapsAndEndExactly) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> L(0.001, 300), V(1, 300), A(10, 5000);
  for (int i = 0; i < 2000; ++i) {
    const double len = L(rng), vmax = V(rng), amax = A(rng);
    const TrapezoidProfile p(len, vmax, amax);
    const double T = p.duration(), dt = T / 400;
    EXPECT_DOUBLE_EQ(p.position(T), len);
    EXPECT_DOUBLE_EQ(p.position(0), 0.0);
    double prev = 0, prev_v = 0;
    for (int k = 1; k <= 400; ++k) {
      const double x = p.position(k * dt), v = (x - prev) / dt;
      EXPECT_GE(x + 1e-12, prev);
      EXPECT_LE(v, vmax * (1 + 1e-9) + 1e-9);
      if (k > 1) {
        EXPECT_LE(std::abs(v - prev_v) / dt, amax * 1.02 + 1e-6);
      }
      prev = x;
      prev_v = v;
    }
  }
}

class TrapezoidTiming : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
};

TEST_F(TrapezoidTiming, TrajectoryVisitsEveryVertexAndTimesAddUp) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 160);
  const Workcell cell(profile);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Stroke> strokes(std::uniform_int_distribution<int>(0, 15)(rng));
    for (auto& s : strokes) {
      const int n = std::uniform_int_distribution<int>(1, 5)(rng);
      for (int k = 0; k < n; ++k) s.points.emplace_back(u(rng), u(rng));
    }
    const Plan plan = order_greedy(strokes, cell.home_on_paper());
    const Trajectory traj = time_plan_trapezoidal(plan, profile);
    ASSERT_FALSE(traj.samples.empty());
    EXPECT_EQ(traj.samples.front().tool_mm, cell.home());
    EXPECT_EQ(traj.samples.back().tool_mm, cell.home());
    const PhaseTimes t = traj.phase_times();
    EXPECT_NEAR(t.total(), traj.duration(), 1e-9);
    for (std::size_t i = 1; i < traj.samples.size(); ++i) {
      const auto& a = traj.samples[i - 1];
      const auto& b = traj.samples[i];
      ASSERT_GT(b.t, a.t);
      const double v = (b.tool_mm - a.tool_mm).norm() / (b.t - a.t);
      const double cap =
          b.phase == MotionPhase::Draw ? profile.motion.draw_speed_mm_s.value : profile.motion.travel_speed_mm_s.value;
      EXPECT_LE(v, cap * (1 + 1e-9));
      if (b.pen_down) {
        EXPECT_NEAR(b.tool_mm.z(), profile.paper.z_mm, 1e-12);
      }
    }
    // Every pen-down vertex of the plan is a waypoint of the trajectory, in order.
    std::size_t cursor = 0;
    int lifts = 0;
    for (const auto& step : plan.steps) {
      for (const Vec2& p : plan.drawn_points(step)) {
        const Vec3 target = cell.paper_to_robot(p);
        while (cursor < traj.samples.size() &&
               !(traj.samples[cursor].waypoint && (traj.samples[cursor].tool_mm - target).norm() < 1e-9))
          ++cursor;
        ASSERT_LT(cursor, traj.samples.size());
      }
    }
    for (std::size_t i = 1; i < traj.samples.size(); ++i)
      lifts += traj.samples[i - 1].pen_down && !traj.samples[i].pen_down;
    EXPECT_EQ(lifts, int(plan.steps.size()));
  }
}

}  // namespace
}  // namespace aisketch
