// robot/pen_up_heights: firmware 4.x pen-up hops cross at the lowest of a few heights, from clearance
// up, at which they are safe G0s. Hand cases, and random hops checked against that rule.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robot/gcode/pen_up_heights.hpp"
#include "robot/firmware/rapid_moves.hpp"
#include "tests/support/default_arm_fixture.hpp"

namespace aisketch {
namespace {

class PenUpHeights : public testing::DefaultArm {
 protected:
  // A stroke ending at a, a hop at heights h1 (over a) and h2 (over b), and a stroke starting at b.
  std::vector<FirmwareMove> hop(const Vec2& a, const Vec2& b, double h1, double h2) const {
    auto at = [&](const Vec2& p, double z) {
      return Vec3(std::round(p.x() * 100) / 100, std::round(p.y() * 100) / 100, std::round(z * 100) / 100);
    };
    return {{at(a - Vec2(3, 0), paper), true, 10, false},
            {at(a, paper), true, 10, false},
            {at(a, paper + h1), false, 100, false},
            {at(b, paper + h2), false, 50, false},
            {at(b, paper), false, 100, false},
            {at(b + Vec2(0, 3), paper), true, 10, false}};
  }
  // The lowest tried height at which the hop is a safe G0, or clearance where none is.
  double expected_height(const Vec3& a, const Vec3& b) const {
    for (double step : kPenUpHeightSteps) {
      const double h = std::round((clear + step) * 100) / 100;
      if (rapid_is_safe(arm, profile, Vec3(a.x(), a.y(), h), Vec3(b.x(), b.y(), h))) return h;
    }
    return clear;
  }
};

TEST_F(PenUpHeights, AShortHopLiftedFullyCrossesJustAboveClearance) {
  std::vector<FirmwareMove> m = hop({200, 10}, {204, 12}, profile.pen_lift_mm, profile.pen_lift_mm);
  const std::vector<FirmwareMove> before = m;
  EXPECT_EQ(place_pen_up_hops(m, arm, profile), 1);
  EXPECT_GE(m[2].to.z(), clear);
  EXPECT_LE(m[2].to.z(), clear + 0.25);
  EXPECT_EQ(m[3].to.z(), m[2].to.z());
  EXPECT_TRUE(rapid_is_safe(arm, profile, m[2].to, m[3].to));
  for (std::size_t i : {0u, 1u, 4u, 5u}) EXPECT_EQ(m[i].to, before[i].to);
  for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].draw, before[i].draw);
}

TEST_F(PenUpHeights, AHopThatBowsAtClearanceGoesAsHighAsItsG0Needs) {
  // Longer and longer hops across the paper until one bows below clearance but not below 4 mm more.
  const Vec2 a(profile.paper.x_mm[0] + 10, profile.paper.y_mm[0] + 10);
  for (double len = 10; len < 200; len += 5) {
    const Vec2 b = a + Vec2(len, len) / std::sqrt(2.0);
    const Vec3 a3(a.x(), a.y(), clear), b3(b.x(), b.y(), clear), up(0, 0, 4);
    if (rapid_is_safe(arm, profile, a3, b3) || !rapid_is_safe(arm, profile, a3 + up, b3 + up)) continue;
    std::vector<FirmwareMove> m = hop(a, b, 20, 20);
    EXPECT_EQ(place_pen_up_hops(m, arm, profile), 1);
    EXPECT_GT(m[2].to.z(), clear);
    EXPECT_LE(m[2].to.z(), clear + 4);
    EXPECT_TRUE(rapid_is_safe(arm, profile, m[2].to, m[3].to));
    EXPECT_NEAR(m[2].to.z(), expected_height(m[2].to, m[3].to), 1e-9);
    return;
  }
  FAIL() << "no hop across the paper bows between clearance and 4 mm above it";
}

TEST_F(PenUpHeights, AHopThatBowsTooMuchForAnyG0CrossesAtClearance) {
  const Vec2 a(profile.paper.x_mm[0] + 10, profile.paper.y_mm[0] + 10),
      b(profile.paper.x_mm[1] - 10, profile.paper.y_mm[1] - 10);
  ASSERT_FALSE(rapid_is_safe(arm, profile, Vec3(a.x(), a.y(), clear + 4), Vec3(b.x(), b.y(), clear + 4)));
  std::vector<FirmwareMove> m = hop(a, b, 20, 20);
  EXPECT_EQ(place_pen_up_hops(m, arm, profile), 1);
  EXPECT_NEAR(m[2].to.z(), clear, 1e-9);
  EXPECT_NEAR(m[3].to.z(), clear, 1e-9);
}

TEST_F(PenUpHeights, AHopAtClearanceThatBowsBelowItIsRaisedJustEnough) {
  // The planner's hop at exactly clearance height bows a little below it as a G0 (it would go as a G1).
  for (double len = 4; len < 40; len += 1) {
    const Vec2 a(200, 10), b = a + Vec2(-len * 0.55, len * 0.83);
    std::vector<FirmwareMove> m = hop(a, b, profile.pen_clearance_mm, profile.pen_clearance_mm);
    if (rapid_is_safe(arm, profile, m[2].to, m[3].to)) continue;
    EXPECT_EQ(place_pen_up_hops(m, arm, profile), 1);
    EXPECT_GT(m[2].to.z(), clear);
    EXPECT_LE(m[2].to.z(), clear + 0.5) << len;
    EXPECT_TRUE(rapid_is_safe(arm, profile, m[2].to, m[3].to));
    return;
  }
  FAIL() << "no hop at clearance bows below it";
}

TEST_F(PenUpHeights, ObstaclesAndOtherShapesAreLeftAlone) {
  RobotProfile with = profile;
  Obstacle pot;
  pot.min_mm = Vec3(300, 150, 0);
  pot.max_mm = Vec3(320, 170, 30);
  with.obstacles.push_back(pot);
  std::vector<FirmwareMove> m = hop({200, 10}, {230, 12}, 5, 5);
  EXPECT_EQ(place_pen_up_hops(m, arm, with), 0);
  EXPECT_EQ(m[2].to.z(), paper + 5);
  // From home (not from the paper) and a hop with a via point: not a lift, hop and drop.
  m = hop({200, 10}, {230, 12}, 5, 5);
  m[1].to.z() = 60;
  EXPECT_EQ(place_pen_up_hops(m, arm, profile), 0);
  m = hop({200, 10}, {230, 12}, 5, 5);
  m.insert(m.begin() + 3, FirmwareMove{Vec3(215, 40, paper + 5), false, 100, false});
  EXPECT_EQ(place_pen_up_hops(m, arm, profile), 0);
}

// Random hops at random heights: each comes out at the height the rule gives, over the same spots,
// no higher than the highest height tried, and safe as a G0 unless it sits at clearance.
TEST_F(PenUpHeights, RandomHopsCrossAtTheLowestSafeHeight) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> x(profile.paper.x_mm[0] + 5, profile.paper.x_mm[1] - 5),
      y(profile.paper.y_mm[0] + 5, profile.paper.y_mm[1] - 5), h(1.0, 8.0), u(0, 1);
  const double highest = clear + kPenUpHeightSteps[std::size(kPenUpHeightSteps) - 1];
  int at_clearance = 0, higher = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec2 a(x(rng), y(rng));
    const Vec2 b = u(rng) < 0.5 ? Vec2(x(rng), y(rng)) : Vec2(a + Vec2(u(rng) * 10 - 5, u(rng) * 10 - 5));
    std::vector<FirmwareMove> m = hop(a, b, h(rng), i % 4 ? h(rng) : profile.pen_clearance_mm);
    const std::vector<FirmwareMove> before = m;
    const int n = place_pen_up_hops(m, arm, profile);
    for (std::size_t k : {0u, 1u, 4u, 5u}) ASSERT_EQ(m[k].to, before[k].to) << i;
    for (std::size_t k : {2u, 3u}) ASSERT_EQ(m[k].to.head<2>(), before[k].to.head<2>()) << i;
    const double want = expected_height(before[2].to, before[3].to);
    EXPECT_NEAR(m[2].to.z(), want, 1e-9) << i;
    EXPECT_EQ(m[2].to.z(), m[3].to.z()) << i;
    EXPECT_EQ(n, before[2].to.z() != want || before[3].to.z() != want ? 1 : 0) << i;
    EXPECT_GE(m[2].to.z(), clear - 1e-9) << i;
    EXPECT_LE(m[2].to.z(), highest + 1e-9) << i;
    if (m[2].to.z() > clear + 1e-9) {
      EXPECT_TRUE(rapid_is_safe(arm, profile, m[2].to, m[3].to)) << i;
      ++higher;
    } else {
      ++at_clearance;
    }
  }
  EXPECT_GT(at_clearance, 100);
  EXPECT_GT(higher, 10);
}

}  // namespace
}  // namespace aisketch
