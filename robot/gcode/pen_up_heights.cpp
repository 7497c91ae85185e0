#include "robot/gcode/pen_up_heights.hpp"

#include <algorithm>
#include <cmath>

#include "robot/firmware/rapid_moves.hpp"

namespace aisketch {

namespace {

double horizontal(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

}  // namespace

int place_pen_up_hops(std::vector<FirmwareMove>& moves, const UarmKinematics& arm, const RobotProfile& profile) {
  if (!profile.obstacles.empty()) return 0;
  // Points are written to 0.01 mm: on a tilted paper the height under the rounded x, y differs a little.
  const double tol = profile.paper.tilted() ? 0.02 : 1e-6;
  auto on_paper = [&](const Vec3& p) { return std::abs(p.z() - profile.paper.z_at(p.x(), p.y())) < tol; };
  int moved = 0;
  for (std::size_t i = 1; i + 2 < moves.size(); ++i) {
    FirmwareMove &up = moves[i], &across = moves[i + 1], &down = moves[i + 2];
    const Vec3 start = moves[i - 1].to;
    // Up from the paper, across at one height or two, and down onto the paper.
    if (up.draw || across.draw || down.draw || !on_paper(start) || !on_paper(down.to)) continue;
    if (horizontal(up.to, start) > 1e-9 || horizontal(across.to, down.to) > 1e-9) continue;
    // Clearance over the higher of the two spots (a level paper: the same height).
    const double clear =
        std::max(profile.paper.z_at(start.x(), start.y()), profile.paper.z_at(down.to.x(), down.to.y())) +
        profile.pen_clearance_mm;
    if (std::min(up.to.z(), across.to.z()) < clear - (profile.paper.tilted() ? 0.02 : 1e-9))
      continue;  // not a hop over clearance
    double height = clear;
    for (double step : kPenUpHeightSteps) {
      const double h = std::round((clear + step) * 100.0) / 100.0;
      if (rapid_is_safe(arm, profile, Vec3(up.to.x(), up.to.y(), h), Vec3(across.to.x(), across.to.y(), h))) {
        height = h;
        break;
      }
    }
    if (up.to.z() != height || across.to.z() != height) ++moved;
    up.to.z() = height;
    across.to.z() = height;
    i += 2;
  }
  return moved;
}

}  // namespace aisketch
