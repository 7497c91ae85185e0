// Ink outlines as CGAL polygons (internal to planning/): traced contours become simple polygons of
// the wanted orientation, and a polygon with holes is checked before a straight skeleton is built,
// since an invalid one can crash CGAL's builder.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace aisketch::outlines {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;  // exact constructions are 5-20x slower here
using Polygon = CGAL::Polygon_2<K>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<K>;

// How a traced pixel contour becomes a polygon: smoothed along the contour (a circular Gaussian of
// `smooth_px` points, which removes the pixel staircase and leaves sub-pixel vertices), then
// simplified (Douglas–Peucker at `simplify_px`). smooth_px = 0 keeps the staircase.
struct OutlineOptions {
  double simplify_px = 0.5;
  double smooth_px = 0.0;
};

// Pixel coordinates are continuous: the traced pixel centres lie at +0.5. When the smoothed contour
// is not a simple polygon the unsmoothed one is tried.
std::optional<Polygon> to_polygon(const std::vector<cv::Point>& contour, const OutlineOptions& options, bool ccw);

// Holes strictly inside the outline and apart from it and from each other.
bool valid_with_holes(const Polygon& outer, const std::vector<Polygon>& holes);

// The outlines of a binary component (RETR_CCOMP contours) as polygons with holes; false when one
// cannot be made valid (then the caller falls back to a raster method).
bool component_outlines(const cv::Mat& component, const OutlineOptions& options, std::vector<PolygonWithHoles>& out);

}  // namespace aisketch::outlines
