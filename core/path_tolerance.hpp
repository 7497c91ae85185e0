// How far the drawn path may stray from the plan's strokes (`--corner-deviation`, mm), and how that
// allowance is shared between the stages that bend it:
// - the written G-code's rounding to 0.01 mm moves each end of a line by at most kWrittenRoundingMm;
// - the firmware 4.x writer merges straight runs of the trajectory's waypoints within merge_mm, and
//   lets a pen-down G0's joint-space bow stray by at most bow_mm (robot/firmware/rapid_moves.hpp);
// - the corner blending takes the rest: each arc, and each chord between its ends (what a controller
//   that draws straight lines between the waypoints draws), within blend_mm of the stroke.
// These add up at worst, so the path the arm is commanded along stays within the total of the strokes.
// (Firmware 4.10 then truncates every piece to whole motor steps, about 0.05 mm at the tool.)
#pragma once

#include <algorithm>

namespace aisketch {

inline constexpr double kDefaultPathToleranceMm = 0.15;
inline constexpr double kWrittenRoundingMm = 0.00708;  // half of 0.01 mm on x and y

struct PathToleranceShares {
  double blend_mm = 0.0;  // corner arcs and their chords
  double merge_mm = 0.0;  // the 4.x writer's merging of straight runs
  double bow_mm = 0.0;    // a pen-down G0's bow off its straight line
};

// Below the rounding nothing more may bend the path, and corners are not blended.
inline PathToleranceShares share_path_tolerance(double total_mm) {
  PathToleranceShares s;
  const double free_mm = total_mm - kWrittenRoundingMm;
  if (free_mm <= 0) return s;
  s.merge_mm = std::min(0.03, 0.2 * free_mm);
  s.bow_mm = std::min(0.02, 0.15 * free_mm);
  s.blend_mm = free_mm - s.merge_mm - s.bow_mm;
  return s;
}

}  // namespace aisketch
