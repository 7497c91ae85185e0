// Centre lines from CGAL: each line-ink outline (a polygon with holes, from the traced contour,
// smoothed to sub-pixel vertices) gets its medial axis, from the Voronoi diagram of its segments or
// its interior straight skeleton (planning/axis_sources.hpp). Spurs shorter than the local half-width are pruned, junction nodes
// closer than their half-widths merge (a T or an X in the drawing is one node), free ends follow
// tapering tips, and the result is a stroke graph for the trail cover.
// Components whose outline cannot be made valid are left for the caller (returned as a mask).
#pragma once

#include <opencv2/core.hpp>

#include "core/progress.hpp"
#include "core/sketch_raster.hpp"
#include "planning/trail_cover.hpp"

namespace aisketch {

// Where the centre lines come from: the Voronoi diagram of the outline's segments (the exact medial
// axis; measured as faithful as the straight skeleton and faster) or the interior straight skeleton.
enum class MedialAxisSource { segment_voronoi, straight_skeleton };

struct MedialAxisOptions {
  MedialAxisSource source = MedialAxisSource::segment_voronoi;
  double outline_simplify_px = 0.5;  // contour simplification before the skeleton
  double outline_smooth_px = 0.7;    // Gaussian along the contour before simplifying (sub-pixel outline)
  double spur_factor = 1.5;          // prune leaf branches shorter than this × the half-width at their junction
  double simplify_px = 0.5;  // Douglas–Peucker on the branches (ends exact); the extractor passes its detail tolerance
  double pen_radius_px = 0.0;  // > 0: free ends run on along tapering tips to this short of the ink's end
  double tip_reach_px = 12.0;  // how far at most
  StageProgress progress;      // ink components done out of all; may throw to stop
};

struct MedialAxis {
  StrokeGraph graph;  // paper millimetres
  cv::Mat leftover;   // ink of the components the skeleton could not take (CV_8UC1, may be all zero)
  int components = 0, fallbacks = 0, spurs_pruned = 0, junctions_merged = 0, tips_extended = 0;
};

MedialAxis medial_axis(const SketchRaster& lines, const MedialAxisOptions& options = {});

}  // namespace aisketch
