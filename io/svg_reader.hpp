// Reads the geometry of an SVG (paths, polylines, polygons, lines, rects, circles, ellipses; group
// transforms; curves and arcs flattened) as polylines in the document's user units.
#pragma once

#include <string>
#include <vector>

#include "core/input_limits.hpp"
#include "core/stroke.hpp"

namespace aisketch {

struct SvgDocument {
  std::vector<Stroke> strokes;        // user units, all transforms applied
  double view_x = 0.0, view_y = 0.0;  // the drawing's box (viewBox, else width/height, else the ink's bounds)
  double view_width = 0.0, view_height = 0.0;
  std::string unit = "px";                            // unit of the root width/height ("mm", "px", "in", …)
  std::string width_attr, height_attr, viewbox_attr;  // the root's own attributes, to write back
  double mm_per_user_unit = 25.4 / 96.0;
};

struct SvgReadOptions {
  double flatten_tolerance = 1e-4;    // curve flattening error, as a fraction of the drawing's diagonal
  double max_abs_coordinate = 1e7;    // larger coordinates are refused as corrupt
  InputLimits limits = kInputLimits;  // file size, nesting, elements, path commands, points
};

// Throws InputError naming the file and the problem (not XML, no <svg> root, NaN or huge coordinates),
// and LimitError for a document past one of `options.limits`, checked before the work it bounds.
SvgDocument read_svg(const std::string& path, const SvgReadOptions& options = {});
SvgDocument parse_svg(const std::string& text, const SvgReadOptions& options = {});

// Places the document's box on the paper (grown to hold any drawing that spills over it): the largest
// uniform scale that fits, centred, aspect kept.
std::vector<Stroke> fit_svg_to_paper(const SvgDocument& doc, double paper_width_mm, double paper_height_mm);

}  // namespace aisketch
