// Short pen-down joins between odd-degree nodes of a stroke graph. Each join makes two odd nodes even,
// which saves a pen lift when it leaves their component with odd nodes to spare; the joins are chosen
// as a matching of the odd nodes (most joins, then least length) over short connections on the ink.
#pragma once

#include "core/sketch_raster.hpp"
#include "planning/trail_cover.hpp"

namespace aisketch {

struct TrailJoinOptions {
  double reach_px = 0.0;    // longest join, sketch px (0: no joins)
  double off_ink_px = 0.0;  // how much of a join may run off the ink (the ink grown by 1 px), sketch px
  int exact_nodes = 12;     // candidate clusters up to this size (at most 20) are matched exactly, larger ones greedily
};

struct TrailJoinStats {
  int candidates = 0;      // node pairs close enough, on the ink
  int joins = 0;           // joins added to the graph
  int dropped = 0;         // matched joins left out because they would have saved no lift
  double joined_mm = 0.0;  // their total length
};

// Adds the joins to `graph` as two-point edges.
TrailJoinStats join_odd_nodes(StrokeGraph& graph, const SketchRaster& sketch, const TrailJoinOptions& options);

}  // namespace aisketch
