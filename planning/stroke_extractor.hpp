// Sketch → strokes, the planner's one entry point. "medial" (the default): black marks split off and
// filled with joined CGAL offset loops, the lines' centre lines from the segment Voronoi diagram of
// their smoothed outlines (planning/medial_axis.hpp), short pen-down joins where they save a lift
// (planning/trail_joins.hpp), covered by the fewest trails. "skeleton": the same from CGAL's straight
// skeleton. "fills": the same with
// centre lines by thinning and free tips pulled in. "thinning": thinned centre lines as the fewest
// trails, no fills. "paper" (the AiSketcher baseline): thinning, every traced branch its own stroke.
#pragma once

#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/sketch_raster.hpp"
#include "core/stroke.hpp"
#include "planning/mark_fill.hpp"
#include "planning/medial_axis.hpp"
#include "planning/thinning_tracer.hpp"
#include "planning/trail_joins.hpp"

namespace aisketch {

enum class ExtractorMethod { Medial, Skeleton, Fills, Thinning, Paper };
inline constexpr ExtractorMethod kDefaultExtractor = ExtractorMethod::Medial;

// Throws std::invalid_argument naming the methods when `name` is not one of them.
ExtractorMethod parse_extractor_method(const std::string& name);
std::string to_string(ExtractorMethod method);
const std::vector<std::string>& extractor_method_names();  // in enum order
// One line for reports.
const char* extractor_description(ExtractorMethod method);

struct StrokeExtractorOptions {
  ExtractorMethod method = kDefaultExtractor;
  double pen_width_mm = 1.2;         // the pen's width on the paper
  ThinningTracerOptions tracer;      // smoothing and simplification (cover_trails follows the method)
  int speckle_px = 0;                // ink components below this area are dropped (and counted)
  double mark_width_brushes = 2.5;   // narrower ink is a line
  double mark_max_elongation = 8.0;  // longer ink is a thick line: splitting it would cost lifts
  double tip_retract_brushes = 0.4;  // fills: free tips pulled in by this many brush widths
  MarkFillOptions fill;              // pen_width_mm is taken from above
  MedialAxisOptions medial;          // medial, skeleton: the CGAL centre lines (source set by the method)
  double join_reach_brushes =
      4.0;  // medial, skeleton: odd nodes this close (brush widths) may be joined pen-down to save a lift (0: never)
  double join_off_ink_px = 0.0;  // medial, skeleton: how much of such a join may leave the ink (grown by 1 px)
  bool paper_floor = false;      // paper: also trace the graph once more to report its trail floor
  StageProgress progress;        // medial, skeleton: ink components done out of all; may throw to stop
};

struct ExtractionStats {
  int specks_removed = 0, line_strokes = 0, fill_strokes = 0;
  int lines_into_fills = 0;  // lines that go on into a mark's fill without a lift
  int medial_fallbacks = 0;  // medial: line components thinned because their outline was degenerate
  TrailJoinStats joins;      // medial: short pen-down joins that save lifts
  std::size_t trail_floor =
      0;  // the fewest strokes for these lines (one per junction-free piece, max(1, odd/2) per graph component) plus one per mark
  MarkFillStats marks;
};

std::vector<Stroke> extract_strokes(const SketchRaster& sketch, const StrokeExtractorOptions& options,
                                    ExtractionStats* stats = nullptr);

}  // namespace aisketch
