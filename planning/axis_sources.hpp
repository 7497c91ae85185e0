// The two CGAL sources of a shape's medial axis (internal to planning/), both appending to an AxisGraph
// in the shape's pixel coordinates with each node's distance to the outline. False when CGAL cannot
// build it (the caller thins the component instead).
#pragma once

#include "planning/axis_graph.hpp"
#include "planning/cgal_outlines.hpp"

namespace aisketch {

// The interior straight skeleton's bisectors between skeleton nodes.
bool add_straight_skeleton_axis(const outlines::PolygonWithHoles& shape, AxisGraph& g);

// The Voronoi diagram of the outline's segments (segment Delaunay graph), its edges inside the shape.
bool add_segment_voronoi_axis(const outlines::PolygonWithHoles& shape, AxisGraph& g);

}  // namespace aisketch
