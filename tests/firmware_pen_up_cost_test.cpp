// robot/firmware_pen_up_cost: the ordering's pen-up cost for firmware 4.x is what the board takes for
// the move the 4.x writer writes (checked against the firmware time estimator on random hops), and
// keeps the MoveCost contract (symmetric, prepared equal bit for bit, a distance-only lower bound).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/uarm_gcode.hpp"
#include "solvers/exact_order.hpp"
#include "solvers/order_bound.hpp"
#include "solvers/trajectory_builder.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

class FirmwarePenUpCostTest : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
  Workcell cell{profile};
  FirmwarePenUpCost cost{profile};

  // The firmware's time (no CPU) for the lines of the one pen-up move between a stroke ending at a
  // and one starting at b, as the writer writes them.
  double written_move_seconds(const Vec2& a, const Vec2& b) const {
    TrajectoryBuilder builder(profile, 0.02);
    const Vec3 start = cell.paper_to_robot(a + Vec2(-2, 1));
    builder.start(start);
    builder.line_to(cell.paper_to_robot(a), profile.motion.draw_speed_mm_s.value, MotionPhase::Draw);
    builder.pen_up_move(cell.paper_to_robot(b));
    builder.line_to(cell.paper_to_robot(b + Vec2(1, 2)), profile.motion.draw_speed_mm_s.value, MotionPhase::Draw);
    Trajectory t = builder.take();
    const std::string gcode = trajectory_to_uarm_gcode(t, profile);
    FirmwareModel model;
    model.start_mm = start;
    const FirmwareEstimate e = estimate_firmware_time(gcode, profile, model);
    EXPECT_TRUE(e.errors.empty());
    // The lines that leave the paper, and the one that comes back down onto it.
    std::vector<std::string> lines;
    for (std::size_t p = 0, q; p < gcode.size(); p = q + 1) {
      q = gcode.find('\n', p);
      if (q == std::string::npos) q = gcode.size();
      lines.push_back(gcode.substr(p, q - p));
    }
    double s = 0;
    bool up = false;
    for (std::size_t i = 0; i < e.line_no.size(); ++i) {
      const std::string& l = lines[std::size_t(e.line_no[i] - 1)];
      const bool on_paper = l.find(" Z0 ") != std::string::npos;
      if (!on_paper) up = true;
      if (up) s += e.line_s[i];
      if (up && on_paper) break;
    }
    return s;
  }
};

TEST_F(FirmwarePenUpCostTest, IsWhatTheFirmwareTakesForTheWrittenMove) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> u(10, cell.paper_width_mm() - 10), v(10, cell.paper_height_mm() - 10),
      hop(-8, 8);
  for (int i = 0; i < 60; ++i) {
    const Vec2 a(u(rng), v(rng));
    const Vec2 b = i % 2 ? Vec2(u(rng), v(rng)) : Vec2(a + Vec2(hop(rng), hop(rng)));
    const double fw = written_move_seconds(a, b), c = cost(a, b);
    ASSERT_GT(fw, 0) << i;
    const double d = (a - b).norm();
    if (d <= 30) {
      // The stroke's last line runs into the lift, and the drop into the next line, at some speed the
      // cost (which starts and ends at rest) leaves out: about 0.045 s over at the documented A5 (0.02 s
      // at the firmware's default A10), the same for every move, so no order gains by it.
      EXPECT_NEAR(c, fw + 0.045, 0.015 + 0.05 * fw)
          << i << ": hop of " << d << " mm from " << a.transpose() << " to " << b.transpose();
    } else {
      // Longer hops that bow too much for a G0 cross as a slower G1, which the cost leaves out.
      EXPECT_GT(c, 0.75 * fw) << i << ": hop of " << d << " mm";
      EXPECT_LT(c, 1.05 * fw + 0.06) << i << ": hop of " << d << " mm";  // the same run-in as above
    }
  }
}

TEST_F(FirmwarePenUpCostTest, ShortHopsCostLessThanLongerOnes) {
  // The planner's own model costs every hop under about 9 mm the same; the board does not.
  const Vec2 a(80, 60);
  double last = 0;
  for (double d : {0.5, 2.0, 5.0, 9.0, 20.0, 50.0}) {
    const double c = cost(a, a + Vec2(d, 0));
    EXPECT_GT(c, last) << d;
    last = c;
  }
}

TEST_F(FirmwarePenUpCostTest, KeepsTheMoveCostContract) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm());
  std::vector<Vec2> pts;
  for (int i = 0; i < 600; ++i) {
    // Far and near pairs alike.
    pts.emplace_back(i % 2 || pts.empty() ? Vec2(u(rng), v(rng)) : Vec2(pts.back() + Vec2(u(rng), v(rng)) / 40.0));
  }
  const std::unique_ptr<MoveCost> fast = cost.prepared(pts);
  ASSERT_TRUE(fast);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 &a = pts[i], &b = pts[i + 1];
    const double c = cost(a, b);
    EXPECT_EQ(c, cost(b, a)) << i;
    EXPECT_EQ(c, (*fast)(a, b)) << i;
    EXPECT_LE(cost.lower_bound((a - b).norm()), c) << i;
    EXPECT_LE(fast->lower_bound((a - b).norm()), c) << i;
  }
  EXPECT_LT(cost.lower_bound(1.0), cost.lower_bound(10.0));
  EXPECT_GT(cost(pts[0], pts[0]), 0.0) << "a lift and a drop, even in place";
}

}  // namespace
}  // namespace aisketch

namespace aisketch {
namespace {

// The ordering bound under this cost (solvers/order_bound: Held–Karp over the stroke ends with the cost
// itself) never exceeds the exact optimum on small random drawings, and sits close under it.
TEST_F(FirmwarePenUpCostTest, TheOrderBoundNeverExceedsTheExactOptimumAndIsClose) {
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> u(5, cell.paper_width_mm() - 5), v(5, cell.paper_height_mm() - 5),
      step(-12, 12);
  const Vec2 home = cell.home_on_paper();
  double share = 0;
  const int trials = 40;
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<Stroke> strokes(2 + rng() % 7);
    for (Stroke& s : strokes) {
      s.closed = rng() % 5 == 0;
      Vec2 p(u(rng), v(rng));
      for (int i = 0, n = 2 + int(rng() % 4); i < n; ++i) {
        s.points.push_back(p);
        p = (p + Vec2(step(rng), step(rng)))
                .cwiseMax(Vec2(1, 1))
                .cwiseMin(Vec2(cell.paper_width_mm() - 1, cell.paper_height_mm() - 1));
      }
    }
    const ExactOrder best = exact_order(strokes, home, cost);
    const OrderBound bound = order_lower_bound(strokes, home, cost);
    EXPECT_LE(bound.value, best.cost * (1 + 1e-9)) << trial;
    share += bound.value / best.cost;
  }
  EXPECT_GT(share / trials, 0.95) << "mean bound over the optimum";
}

}  // namespace
}  // namespace aisketch
