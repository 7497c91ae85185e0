#include "kinematics/workcell_check.hpp"

#include <cmath>
#include <sstream>

#include "io/json_fields.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"

namespace aisketch {

namespace {

std::string point_text(const Vec3& p) {
  std::ostringstream os;
  os.precision(4);
  os << "(x " << p.x() << ", y " << p.y() << ", z " << p.z() << ")";
  return os.str();
}

}  // namespace

void validate_workcell(const RobotProfile& profile) {
  const UarmKinematics arm(profile);
  const Workcell cell(profile);
  const double W = cell.paper_width_mm(), H = cell.paper_height_mm();
  auto reachable = [&](const Vec3& p, const std::string& what) {
    JointAngles q;
    const LimitViolation v = arm.solve(p, q);
    if (v != LimitViolation::None) throw ConfigError(what + " " + point_text(p) + " is out of reach: " + to_string(v));
  };
  const std::array<std::pair<const char*, Vec2>, 4> corners = {
      {{"top-left", {0, 0}}, {"top-right", {W, 0}}, {"bottom-right", {W, H}}, {"bottom-left", {0, H}}}};
  for (double lift : {0.0, profile.pen_lift_mm}) {
    for (const auto& [name, uv] : corners)
      reachable(cell.paper_to_robot(uv, lift), std::string("paper corner ") + name);
  }
  const int nu = std::max(2, int(std::ceil(W / 5.0))), nv = std::max(2, int(std::ceil(H / 5.0)));
  for (double lift : {0.0, profile.pen_lift_mm}) {
    for (int i = 0; i <= nu; ++i) {
      for (int k = 0; k <= nv; ++k) reachable(cell.paper_to_robot(Vec2(W * i / nu, H * k / nv), lift), "paper point");
    }
  }
  reachable(profile.home_mm, "home");
  const PaperArea& paper = profile.paper;
  const double cx = 0.5 * (paper.x_mm[0] + paper.x_mm[1]), cy = 0.5 * (paper.y_mm[0] + paper.y_mm[1]);
  for (const Obstacle& o : profile.obstacles) {
    if (o.min_mm.z() >= paper.z_max() + profile.pen_lift_mm) continue;  // hangs above the pen's travel
    const double ox = std::max(0.0, std::min(o.max_mm.x(), paper.x_mm[1]) - std::max(o.min_mm.x(), paper.x_mm[0]));
    const double oy = std::max(0.0, std::min(o.max_mm.y(), paper.y_mm[1]) - std::max(o.min_mm.y(), paper.y_mm[0]));
    const bool centre = cx > o.min_mm.x() && cx < o.max_mm.x() && cy > o.min_mm.y() && cy < o.max_mm.y();
    if (centre || ox * oy > 0.25 * paper.width_mm() * paper.height_mm()) {
      throw ConfigError("obstacle '" + o.name +
                        "' covers the paper; move it or the paper (clamps at the edges are fine)");
    }
  }
}

}  // namespace aisketch
