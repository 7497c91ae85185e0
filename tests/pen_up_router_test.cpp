// FCL finds a planted collision (a paper clamp in the way of a pen-up move), OMPL routes around it and
// the timed detour passes the safety checker; an unroutable move names its two strokes.
#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "kinematics/arm_collision.hpp"
#include "kinematics/workcell.hpp"
#include "planning/pen_up_router.hpp"
#include "robot/motion/safety_check.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/trapezoid_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

// A clamp over the paper's top-left corner: 25 × 25 mm of paper, 10 mm tall (the pen travels at 5 mm).
RobotProfile with_box(Vec2 uv_min, Vec2 uv_max, double height, const std::string& name) {
  RobotProfile p = load_robot_profile(testing::default_profile());
  const Workcell cell(p);
  const Vec3 a = cell.paper_to_robot(uv_min), b = cell.paper_to_robot(uv_max);
  Obstacle o;
  o.name = name;
  o.min_mm = Vec3(std::min(a.x(), b.x()), std::min(a.y(), b.y()), p.paper.z_mm);
  o.max_mm = Vec3(std::max(a.x(), b.x()), std::max(a.y(), b.y()), p.paper.z_mm + height);
  p.obstacles.push_back(o);
  return p;
}

Plan two_strokes(const RobotProfile& p) {
  Plan plan;
  plan.home_mm = Workcell(p).home_on_paper();
  plan.strokes.resize(2);
  plan.strokes[0].points = {{5, 40}, {5, 35}};  // below the clamp
  plan.strokes[1].points = {{40, 5}, {45, 5}};  // right of it: the straight move between them crosses it
  plan.steps = {{0, false, 0}, {1, false, 0}};
  connect_pen_up_moves(plan);
  return plan;
}

TEST(ArmCollision, FindsThePlantedClampAndNothingElse) {
  const RobotProfile clamp = with_box({0, 0}, {25, 25}, 10, "clamp");
  const Workcell cell(clamp);
  const ArmCollisionChecker checker(clamp);
  const UarmKinematics kin(clamp);
  ASSERT_TRUE(checker.has_obstacles());
  JointAngles q;
  ASSERT_EQ(kin.solve(cell.paper_to_robot({12, 12}, 5), q), LimitViolation::None);
  const auto hit = checker.check(q);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->obstacle, "clamp");
  EXPECT_EQ(hit->part, "pen");
  ASSERT_EQ(kin.solve(cell.paper_to_robot({80, 80}, 0), q), LimitViolation::None);
  EXPECT_FALSE(checker.check(q).has_value()) << "drawing in the middle of the paper touches nothing";
  ASSERT_EQ(kin.solve(cell.paper_to_robot({12, 12}, 15), q), LimitViolation::None);
  EXPECT_FALSE(checker.check(q).has_value()) << "15 mm up clears a 10 mm clamp";
  EXPECT_TRUE(checker.check_segment(cell.paper_to_robot({5, 35}, 5), cell.paper_to_robot({40, 5}, 5)).has_value());
  EXPECT_FALSE(ArmCollisionChecker(load_robot_profile(testing::default_profile())).has_obstacles());
}

TEST(PenUpRouter, RoutesAroundTheClampAndTheTrajectoryIsSafe) {
  const RobotProfile clamp = with_box({0, 0}, {25, 25}, 10, "clamp");
  // Unrouted, the straight pen-up move runs the pen through the clamp.
  const Plan direct = two_strokes(clamp);
  const SafetyReport bad = check_trajectory_safety(time_plan_trapezoidal(direct, clamp), clamp);
  EXPECT_FALSE(bad.ok());
  ASSERT_FALSE(bad.first.empty());
  EXPECT_NE(bad.first.front().what.find("clamp"), std::string::npos) << bad.first.front().describe();

  Plan plan = two_strokes(clamp);
  const RouterStats stats = route_pen_up_moves(plan, clamp);
  EXPECT_EQ(stats.blocked, 1);
  EXPECT_EQ(stats.checked, 3);
  ASSERT_FALSE(plan.moves[1].via.empty());
  EXPECT_TRUE(plan.moves[0].via.empty());
  for (const Trajectory& t : {time_plan_trapezoidal(plan, clamp), time_plan_optimal(plan, clamp)}) {
    const SafetyReport ok = check_trajectory_safety(t, clamp);
    EXPECT_TRUE(ok.ok()) << (ok.first.empty() ? "" : ok.first.front().describe());
  }
}

TEST(PenUpRouter, AMoveNotFoundInTimeNamesItsTwoStrokes) {
  const RobotProfile clamp = with_box({0, 0}, {25, 25}, 10, "clamp");
  Plan plan = two_strokes(clamp);
  RouterOptions o;
  o.time_limit_s = 0.0;  // OMPL gets no time at all
  try {
    route_pen_up_moves(plan, clamp, o);
    FAIL() << "routed without any planning time";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("from stroke 0 to stroke 1"), std::string::npos) << what;
    EXPECT_NE(what.find("'clamp'"), std::string::npos) << what;
  }
}

TEST(PenUpRouter, AStrokeUnderAnObstacleIsNamed) {
  const RobotProfile wall = with_box({30, 0}, {55, 12}, 300, "wall");  // stands on the second stroke
  Plan plan = two_strokes(wall);
  try {
    route_pen_up_moves(plan, wall);
    FAIL() << "routed into a wall";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("stroke 1 starts under an obstacle"), std::string::npos) << what;
    EXPECT_NE(what.find("'wall'"), std::string::npos) << what;
  }
}

TEST(PenUpRouter, WithoutObstaclesNothingIsTouched) {
  const RobotProfile p = load_robot_profile(testing::default_profile());
  Plan plan = two_strokes(p);
  const RouterStats stats = route_pen_up_moves(plan, p);
  EXPECT_EQ(stats.checked, 0);
  for (const auto& m : plan.moves) EXPECT_TRUE(m.via.empty());
}

}  // namespace
}  // namespace aisketch
