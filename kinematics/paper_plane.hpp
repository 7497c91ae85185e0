// The paper's plane from points the pen touched on it (calibrate: the user guides the released arm to
// 3 or 4 spots, read back with P2220), as the profile stores it: the height at the paper rectangle's
// centre and the slopes along x and y (robot frame, mm per mm). With 3 points the plane passes through
// all of them; with more it is the least-squares fit and the residual says how uneven the paper lies.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct PaperPlaneFit {
  double z_mm = 0.0;  // at the paper rectangle's centre
  double slope_x = 0.0, slope_y = 0.0;
  double max_residual_mm = 0.0;  // the farthest touched point from the plane, vertically
  double tilt_deg = 0.0;         // the plane's angle to level
};

// Throws std::invalid_argument (naming why) for fewer than 3 points, points that span too little of the
// paper (under 40 mm in x or in y, or nearly on one line), or a plane steeper than the profile accepts
// (0.2 mm per mm).
PaperPlaneFit fit_paper_plane(const std::vector<Vec3>& touched, const PaperArea& paper);

// Where to ask the user to touch: the paper's corners inset by inset_mm (3: the two far corners and the
// near left one; 4: all four), robot frame at the profile's paper height.
std::vector<Vec3> plane_probe_points(const PaperArea& paper, int count, double inset_mm = 15.0);

}  // namespace aisketch
