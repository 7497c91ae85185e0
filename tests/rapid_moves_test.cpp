// robot/rapid_moves: which pen-up moves may run as firmware 4.10's G0 (one joint-space block whose
// tool path bows). Hand cases, and random moves checked against a dense walk of the joints' line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "kinematics/workcell.hpp"
#include "robot/firmware/rapid_moves.hpp"
#include "tests/support/default_arm_fixture.hpp"

namespace aisketch {
namespace {

struct Walk {
  double lowest = 1e9;        // mm, the lowest point of the bent path
  double sideways_low = 0.0;  // mm, the farthest sideways from both ends while below clearance
};

Walk walk(const UarmKinematics& arm, const RobotProfile& profile, const Vec3& a, const Vec3& b) {
  Walk w;
  const double clear = profile.paper.z_mm + profile.pen_clearance_mm;
  for (int k = 0; k <= 2000; ++k) {
    const Vec3 p = *rapid_point(arm, a, b, k / 2000.0);
    w.lowest = std::min(w.lowest, p.z());
    if (p.z() < clear - kRapidPaperTolMm) {
      w.sideways_low = std::max(
          w.sideways_low, std::min(std::hypot(p.x() - a.x(), p.y() - a.y()), std::hypot(p.x() - b.x(), p.y() - b.y())));
    }
  }
  return w;
}

class RapidMoves : public testing::DefaultArm {
 protected:
  Vec3 centre{(profile.paper.x_mm[0] + profile.paper.x_mm[1]) / 2, (profile.paper.y_mm[0] + profile.paper.y_mm[1]) / 2,
              profile.paper.z_mm};
};

TEST_F(RapidMoves, TheEndsOfTheJointLineAreTheMovesEnds) {
  const Vec3 a = centre + Vec3(-30, 20, 3), b = centre + Vec3(25, -40, 8);
  EXPECT_LT((*rapid_point(arm, a, b, 0.0) - a).norm(), 1e-6);
  EXPECT_LT((*rapid_point(arm, a, b, 1.0) - b).norm(), 1e-6);
  EXPECT_FALSE(rapid_point(arm, a, Vec3(2000, 0, 0), 0.5).has_value());
}

TEST_F(RapidMoves, LiftsAndDropsAreSafe) {
  EXPECT_TRUE(rapid_is_safe(arm, profile, centre, centre + Vec3(0, 0, profile.pen_lift_mm)));
  EXPECT_TRUE(rapid_is_safe(arm, profile, centre + Vec3(0, 0, 1), centre));
  EXPECT_TRUE(rapid_is_safe(arm, profile, profile.home_mm, centre + Vec3(0, 0, profile.pen_lift_mm)));
}

TEST_F(RapidMoves, ALongHopAtClearanceHeightBowsBelowItAndIsRefused) {
  // Across the paper at exactly clearance height: the joints' line bows off the straight one.
  const Vec3 a(profile.paper.x_mm[0] + 10, profile.paper.y_mm[0] + 10, clear),
      b(profile.paper.x_mm[1] - 10, profile.paper.y_mm[1] - 10, clear);
  const Walk w = walk(arm, profile, a, b);
  ASSERT_LT(w.lowest, clear - 0.1) << "this hop bows downwards";
  EXPECT_FALSE(rapid_is_safe(arm, profile, a, b));
  EXPECT_FALSE(rapid_is_safe(arm, profile, b, a));
  // The same hop higher up stays clear of the paper and above clearance.
  const Vec3 lift(0, 0, clear - w.lowest + 1.0);
  EXPECT_TRUE(rapid_is_safe(arm, profile, a + lift, b + lift));
}

TEST_F(RapidMoves, ObstaclesOrUnreachableEndsMeanAG1) {
  RobotProfile with = profile;
  Obstacle o;
  o.min_mm = Vec3(300, 150, 0);
  o.max_mm = Vec3(320, 170, 30);
  with.obstacles.push_back(o);
  EXPECT_FALSE(rapid_is_safe(arm, with, centre, centre + Vec3(0, 0, 5)));
  EXPECT_FALSE(rapid_is_safe(arm, profile, centre + Vec3(0, 0, 5), Vec3(2000, 0, 5)));
}

// Random pen-up moves between paper points at random heights: whatever is accepted keeps both rules
// on a walk eight times denser than the check's; whatever a dense walk shows breaking a rule by more
// than the sampling can hide is refused.
TEST_F(RapidMoves, RandomMovesAgreeWithADenseWalk) {
  std::mt19937 rng(18);
  std::uniform_real_distribution<double> x(profile.paper.x_mm[0], profile.paper.x_mm[1]),
      y(profile.paper.y_mm[0], profile.paper.y_mm[1]), h(0.0, 6.0);
  int safe = 0, refused = 0;
  for (int i = 0; i < 600; ++i) {
    Vec3 a(x(rng), y(rng), paper), b(x(rng), y(rng), paper);
    const int kind = i % 3;  // 0: a lift or drop, 1: a hop at random heights, 2: a short hop
    if (kind == 0) b = Vec3(a.x(), a.y(), paper + h(rng));
    if (kind == 1) a.z() += h(rng), b.z() += h(rng);
    if (kind == 2) b = a + Vec3(x(rng) / 40 - 5, y(rng) / 40, 0), a.z() += h(rng), b.z() += h(rng);
    const Walk w = walk(arm, profile, a, b);
    if (rapid_is_safe(arm, profile, a, b)) {
      ++safe;
      EXPECT_GE(w.lowest, paper - kRapidPaperTolMm - 0.005) << i;
      EXPECT_LE(w.sideways_low, kRapidSmearMm + 0.05) << i;
    } else {
      ++refused;
    }
    if (w.lowest < paper - 0.05 || w.sideways_low > 0.5) {
      EXPECT_FALSE(rapid_is_safe(arm, profile, a, b)) << i;
    }
  }
  EXPECT_GT(safe, 150);
  EXPECT_GT(refused, 50);
}

}  // namespace
}  // namespace aisketch
