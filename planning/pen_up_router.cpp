#include "planning/pen_up_router.hpp"

#include <chrono>
#include <cmath>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "core/input_error.hpp"
#include "kinematics/arm_collision.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"

namespace aisketch {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::string endpoint_name(const Plan& plan, std::size_t move, bool from) {
  if (from && move == 0) return "home";
  if (!from && move >= plan.steps.size()) return "home";
  return "stroke " + std::to_string(plan.steps[from ? move - 1 : move].stroke);
}

class Router {
 public:
  Router(const RobotProfile& p, const RouterOptions& o) : profile_(p), options_(o), kin_(p), cell_(p), collision_(p) {}

  bool has_obstacles() const { return collision_.has_obstacles(); }

  // The first collision along the move as the timing stage runs it.
  std::optional<CollisionHit> direct_hit(const Vec3& from, const Vec3& to) const {
    const double z_from = cell_.height_above_paper(from), z_to = cell_.height_above_paper(to);
    const Vec3 a = z_from < profile_.pen_lift_mm ? Vec3(from + Vec3(0, 0, profile_.pen_lift_mm - z_from)) : from;
    const Vec3 b = z_to < profile_.pen_lift_mm ? Vec3(to + Vec3(0, 0, profile_.pen_lift_mm - z_to)) : to;
    // The overlapped move leaves sideways once the pen is `clearance` up, so that level is checked too.
    const Vec3 c(0, 0, profile_.pen_clearance_mm);
    const Vec3 ca = z_from < profile_.pen_clearance_mm ? Vec3(from + c) : from,
               cb = z_to < profile_.pen_clearance_mm ? Vec3(to + c) : to;
    for (const auto& [p, q] : {std::pair{from, a}, std::pair{a, b}, std::pair{b, to}, std::pair{ca, cb}}) {
      if (auto hit = collision_.check_segment(p, q, options_.check_step_mm)) return hit;
    }
    return std::nullopt;
  }

  // What sits on a lifted endpoint itself (then no detour can help).
  std::optional<CollisionHit> endpoint_hit(const Vec3& p) const {
    JointAngles q;
    if (kin_.solve(p, q) != LimitViolation::None) return std::nullopt;
    return collision_.check(q);
  }

  // Via points (u, v, height) of a collision-free detour between the lifted endpoints, or empty.
  std::vector<Vec3> detour(const Vec3& a, const Vec3& b) const {
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    ob::RealVectorBounds bounds(3);
    const JointLimits& l = profile_.limits;
    bounds.setLow(0, l.base[0]), bounds.setHigh(0, l.base[1]);
    bounds.setLow(1, l.lower_arm[0]), bounds.setHigh(1, l.lower_arm[1]);
    bounds.setLow(2, l.upper_arm[0]), bounds.setHigh(2, l.upper_arm[1]);
    space->setBounds(bounds);
    space->setLongestValidSegmentFraction(0.005);
    og::SimpleSetup ss(space);
    const double min_z = profile_.paper.z_max() + profile_.pen_clearance_mm;  // above the highest paper
    ss.setStateValidityChecker([this, min_z](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      const JointAngles q{v->values[0], v->values[1], v->values[2]};
      if (kin_.check(q) != LimitViolation::None) return false;
      if (kin_.forward(q).z() < min_z) return false;
      return !collision_.check(q).has_value();
    });
    JointAngles qa, qb;
    if (kin_.solve(a, qa) != LimitViolation::None || kin_.solve(b, qb) != LimitViolation::None) return {};
    ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
    start[0] = qa.base, start[1] = qa.lower, start[2] = qa.upper;
    goal[0] = qb.base, goal[1] = qb.lower, goal[2] = qb.upper;
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    if (ss.solve(options_.time_limit_s) != ob::PlannerStatus::EXACT_SOLUTION) return {};
    ss.simplifySolution(0.2);
    og::PathGeometric path = ss.getSolutionPath();
    path.interpolate(std::max<unsigned>(2, unsigned(path.length() / 2.0)));  // about every 2°
    // The timing stage moves in straight tool lines between via points: keep the fewest points whose
    // straight lines stay clear.
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      const auto* v = path.getState(unsigned(i))->as<ob::RealVectorStateSpace::StateType>();
      pts.push_back(kin_.forward({v->values[0], v->values[1], v->values[2]}));
    }
    pts.front() = a;
    pts.back() = b;
    std::vector<Vec3> kept{a};
    std::size_t i = 0;
    while (i + 1 < pts.size()) {
      std::size_t j = pts.size() - 1;
      while (j > i + 1 && !segment_clear(pts[i], pts[j], min_z)) --j;
      if (j == i + 1 && !segment_clear(pts[i], pts[j], min_z)) return {};  // even the dense step is blocked
      kept.push_back(pts[j]);
      i = j;
    }
    std::vector<Vec3> via;
    for (std::size_t k = 1; k + 1 < kept.size(); ++k) {
      const Vec2 uv = cell_.robot_to_paper(kept[k]);
      via.emplace_back(uv.x(), uv.y(), cell_.height_above_paper(kept[k]));
    }
    if (via.empty())
      via.emplace_back(cell_.robot_to_paper(a).x(), cell_.robot_to_paper(a).y(), cell_.height_above_paper(a));
    return via;
  }

 private:
  bool segment_clear(const Vec3& p, const Vec3& q, double min_z) const {
    const int n = std::max(1, int(std::ceil((q - p).norm() / options_.check_step_mm)));
    for (int k = 0; k <= n; ++k) {
      const Vec3 x = p + (q - p) * (double(k) / n);
      JointAngles j;
      if (x.z() < min_z - 1e-9 || kin_.solve(x, j) != LimitViolation::None || collision_.check(j)) return false;
    }
    return true;
  }

  const RobotProfile& profile_;
  RouterOptions options_;
  UarmKinematics kin_;
  Workcell cell_;
  ArmCollisionChecker collision_;
};

}  // namespace

RouterStats route_pen_up_moves(Plan& plan, const RobotProfile& profile, const RouterOptions& options) {
  RouterStats stats;
  const Router router(profile, options);
  if (!router.has_obstacles()) return stats;
  const auto t0 = std::chrono::steady_clock::now();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed);
  const Workcell cell(profile);
  // Where each move starts and ends as the timing stage sees them: stroke ends on the paper, home in the air.
  Vec3 at = cell.home();
  for (std::size_t k = 0; k <= plan.steps.size(); ++k) {
    Vec3 to = cell.home();
    Vec3 next_at = cell.home();
    if (k < plan.steps.size()) {
      const auto pts = plan.drawn_points(plan.steps[k]);
      if (pts.empty()) continue;
      to = cell.paper_to_robot(pts.front());
      next_at = cell.paper_to_robot(pts.back());
    }
    ++stats.checked;
    if (const auto hit = router.direct_hit(at, to)) {
      ++stats.blocked;
      const Vec3 lift(0, 0, profile.pen_lift_mm);
      const Vec3 a = cell.height_above_paper(at) < profile.pen_lift_mm ? Vec3(at + lift) : at;
      const Vec3 b = cell.height_above_paper(to) < profile.pen_lift_mm ? Vec3(to + lift) : to;
      for (const auto& [p, from] : {std::pair{a, true}, std::pair{b, false}}) {
        if (const auto under = router.endpoint_hit(p)) {
          throw InputError(endpoint_name(plan, k, from) + (from ? " ends" : " starts") + " under an obstacle (" +
                           under->describe() + " with the pen lifted); move the obstacle or the drawing");
        }
      }
      std::vector<Vec3> via = router.detour(a, b);
      if (via.empty()) {
        throw InputError("no collision-free pen-up move from " + endpoint_name(plan, k, true) + " to " +
                         endpoint_name(plan, k, false) + " (the direct move: " + hit->describe() +
                         "; OMPL found no way around in " + std::to_string(options.time_limit_s) + " s)");
      }
      if (k < plan.moves.size()) plan.moves[k].via = std::move(via);
    }
    at = next_at;
  }
  stats.planning_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace aisketch
