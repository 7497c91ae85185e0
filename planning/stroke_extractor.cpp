#include "planning/stroke_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/named_enum.hpp"
#include "planning/ink_coverage.hpp"
#include "planning/ink_split.hpp"
#include "planning/medial_axis.hpp"
#include "planning/stroke_filters.hpp"

namespace aisketch {

namespace {

// Fills the marks; open lines that end at a mark (within keep_tips) go on into its fill without a lift: the fill
// starts on the mark's outline nearest the line's end, and the pen-down step between them must stay
// on the ink (1 px tolerance). Returns the lines not joined, then the fills (joined or not).
std::vector<Stroke> fill_marks_from_lines(std::vector<Stroke> strokes, const cv::Mat& marks, const SketchRaster& sketch,
                                          const cv::Mat& keep_tips, MarkFillOptions fill, double brush_px,
                                          ExtractionStats& st) {
  std::vector<Vec2> entries;
  std::vector<std::pair<std::size_t, bool>> entry_end;  // (line stroke, at its front)
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const Stroke& l = strokes[k];
    if (l.closed || l.points.size() < 2) continue;
    for (const bool front : {true, false}) {
      const Vec2 px = sketch.mm_to_px(front ? l.points.front() : l.points.back());
      const int x = int(px.x()), y = int(px.y());
      if (x < 0 || y < 0 || x >= keep_tips.cols || y >= keep_tips.rows || !keep_tips.at<uchar>(y, x)) continue;
      entries.push_back(front ? l.points.front() : l.points.back());
      entry_end.emplace_back(k, front);
    }
  }
  std::vector<int> entry_of;
  fill.entry_reach_px = std::max(2, int(std::ceil(brush_px)));
  std::vector<Stroke> fills = fill_marks(marks, sketch, fill, &st.marks, entries, &entry_of);
  std::vector<bool> line_used(strokes.size(), false);
  std::vector<Stroke> joined;
  for (std::size_t f = 0; f < fills.size(); ++f) {
    const int e = entry_of[f];
    const bool usable = e >= 0 && !line_used[entry_end[std::size_t(e)].first];
    const auto [k, front] = usable ? entry_end[std::size_t(e)] : std::pair<std::size_t, bool>{0, false};
    if (!usable ||
        off_ink_px(sketch, front ? strokes[k].points.front() : strokes[k].points.back(), fills[f].points.front()) > 0) {
      joined.push_back(std::move(fills[f]));
      continue;
    }
    line_used[k] = true;
    Stroke merged = std::move(strokes[k]);
    if (front) std::reverse(merged.points.begin(), merged.points.end());  // the line ends at the entry
    merged.kind = StrokeKind::Fill;
    merged.points.insert(merged.points.end(), fills[f].points.begin(), fills[f].points.end());
    joined.push_back(std::move(merged));
    ++st.lines_into_fills;
  }
  std::vector<Stroke> out;
  for (std::size_t k = 0; k < strokes.size(); ++k)
    if (!line_used[k]) out.push_back(std::move(strokes[k]));
  st.line_strokes = int(out.size());
  for (Stroke& j : joined) out.push_back(std::move(j));
  return out;
}

}  // namespace

const std::vector<std::string>& extractor_method_names() {
  static const std::vector<std::string> names = {"medial", "skeleton", "fills", "thinning", "paper"};
  return names;
}

std::string to_string(ExtractorMethod method) { return extractor_method_names().at(std::size_t(method)); }

ExtractorMethod parse_extractor_method(const std::string& name) {
  return parse_named<ExtractorMethod>(name, extractor_method_names(), "extractor");
}

const char* extractor_description(ExtractorMethod method) {
  switch (method) {
    case ExtractorMethod::Medial:
      return "CGAL segment-Voronoi centre lines + fewest-trails cover with pen-down joins, black marks filled";
    case ExtractorMethod::Skeleton: return "the same with CGAL straight-skeleton centre lines";
    case ExtractorMethod::Fills: return "thinning + fewest-trails cover, tips pulled in, black marks filled";
    case ExtractorMethod::Thinning: return "thinning + fewest-trails cover";
    case ExtractorMethod::Paper: return "paper (thinning, one stroke per branch)";
  }
  return "unknown";
}

std::vector<Stroke> extract_strokes(const SketchRaster& input, const StrokeExtractorOptions& o,
                                    ExtractionStats* stats) {
  ExtractionStats st;
  SketchRaster sketch = input;
  if (o.speckle_px > 1) {
    sketch.ink = input.ink.clone();
    st.specks_removed = remove_ink_specks(sketch.ink, o.speckle_px);
  }
  std::vector<Stroke> strokes;
  ThinningTracerOptions tracer = o.tracer;
  if (o.method == ExtractorMethod::Paper) {
    tracer.tip_retract_mm = 0;
    if (o.paper_floor) {
      tracer.cover_trails = true;  // only to count the floor of the same drawing
      extract_strokes_by_thinning(sketch, tracer, &st.trail_floor);
    }
    tracer.cover_trails = false;
    strokes = extract_strokes_by_thinning(sketch, tracer);
    st.line_strokes = int(strokes.size());
  } else {
    const bool centre_lines = o.method == ExtractorMethod::Medial || o.method == ExtractorMethod::Skeleton;
    const bool fills = o.method == ExtractorMethod::Fills || centre_lines;
    tracer.cover_trails = true;
    tracer.tip_retract_mm = fills ? o.tip_retract_brushes * o.pen_width_mm : 0.0;
    const double brush_px = o.pen_width_mm / sketch.mm_per_px;
    InkSplit split;
    if (fills)
      split = split_ink(sketch.ink, brush_px, o.mark_width_brushes, o.mark_max_elongation);
    else
      split.lines = sketch.ink, split.marks = cv::Mat::zeros(sketch.ink.size(), CV_8UC1);
    SketchRaster lines = sketch;
    lines.ink = split.lines;
    if (split.mark_count > 0) {
      // A line's end within a pen width of a mark runs into it (thinning leaves ends half a line short).
      const int reach = 2 * std::max(2, int(std::ceil(brush_px))) + 1;
      cv::dilate(split.marks, tracer.keep_tips, cv::getStructuringElement(cv::MORPH_ELLIPSE, {reach, reach}));
    }
    if (centre_lines) {
      // CGAL's medial axis for the lines; what it cannot take (degenerate outlines) is thinned.
      MedialAxisOptions medial = o.medial;
      medial.source =
          o.method == ExtractorMethod::Medial ? MedialAxisSource::segment_voronoi : MedialAxisSource::straight_skeleton;
      medial.simplify_px = tracer.simplify_px;  // the detail knob, as for thinning
      medial.pen_radius_px = 0.5 * brush_px;
      medial.progress = o.progress;
      MedialAxis axis = medial_axis(lines, medial);
      st.medial_fallbacks = axis.fallbacks;
      // No tip retraction: the skeleton's ends already sit about half a line width inside the tips,
      // and tapering tips are followed to a pen radius short of their end (measured: pulling them in
      // further loses more recall than it gains).
      st.trail_floor = trail_floor(axis.graph);  // of the centre lines as found, before any joins
      st.joins = join_odd_nodes(axis.graph, sketch, {o.join_reach_brushes * brush_px, o.join_off_ink_px});
      strokes = cover_with_trails(axis.graph);
      if (cv::countNonZero(axis.leftover) > 0) {
        SketchRaster rest = lines;
        rest.ink = axis.leftover;
        std::size_t rest_floor = 0;
        for (Stroke& s : extract_strokes_by_thinning(rest, tracer, &rest_floor)) strokes.push_back(std::move(s));
        st.trail_floor += rest_floor;
      }
    } else {
      strokes = extract_strokes_by_thinning(lines, tracer, &st.trail_floor);
    }
    st.line_strokes = int(strokes.size());
    st.trail_floor += std::size_t(split.mark_count);
    if (split.mark_count > 0) {
      MarkFillOptions fill = o.fill;
      fill.pen_width_mm = o.pen_width_mm;
      strokes = fill_marks_from_lines(std::move(strokes), split.marks, sketch, tracer.keep_tips, fill, brush_px, st);
    }
    st.fill_strokes = int(strokes.size()) - st.line_strokes;
  }
  if (stats) *stats = st;
  return strokes;
}

}  // namespace aisketch
