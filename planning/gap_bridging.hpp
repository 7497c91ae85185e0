// Gap bridging: two open line ends that continue each other are joined by a short pen-down step, so a
// line the sketch broke in two is drawn in one go and costs one lift less. Ends continue each other
// when the gap between them is short and each line's direction, carried across the gap, turns by
// little; ends closer than half a pen width (the pen covers such a gap anyway) are joined whatever
// their directions. Each end is bridged at most once, shortest and straightest first, and never back
// onto its own chain (that would close a loop without saving a lift). Fills are left alone.
// Units: paper millimetres and degrees; lengths given in pen widths scale with the pen.
#pragma once

#include <vector>

#include "core/stroke.hpp"

namespace aisketch {

struct GapBridgeOptions {
  double max_gap_brushes = 3.0;  // longest bridge, pen widths
  double snap_brushes = 0.5;     // ends this close are joined whatever their directions, pen widths
  double max_turn_deg = 50.0;    // the most each line's end direction may turn onto the bridge
  double tangent_mm = 2.0;       // arc length over which an end's direction is measured
};

struct GapBridgeStats {
  int candidates = 0;       // end pairs that qualified
  int bridges = 0;          // joins made (each one lift fewer)
  double bridged_mm = 0.0;  // their total length
};

// Joins in place: bridged strokes become one; the others keep their order.
GapBridgeStats bridge_gaps(std::vector<Stroke>& strokes, double pen_mm, const GapBridgeOptions& options);

}  // namespace aisketch
