#include "planning/stroke_extractor.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "planning/ink_split.hpp"
#include "planning/stroke_filters.hpp"

namespace aisketch {

std::vector<Stroke> extract_strokes(const SketchRaster& input, const StrokeExtractorOptions& o, ExtractionStats* stats) {
  if (o.method != "thinning" && o.method != "fills" && o.method != "paper") {
    throw std::invalid_argument("extractor must be 'thinning', 'fills' or 'paper', not '" + o.method + "'");
  }
  ExtractionStats st;
  SketchRaster sketch = input;
  if (o.speckle_px > 1) {
    sketch.ink = input.ink.clone();
    st.specks_removed = remove_specks(sketch.ink, o.speckle_px);
  }
  std::vector<Stroke> strokes;
  ThinningTracerOptions tracer = o.tracer;
  if (o.method == "paper") {
    tracer.cover_trails = false;
    tracer.tip_retract_mm = 0;
    if (o.paper_floor) {
      tracer.cover_trails = true;  // only to count the floor of the same drawing
      extract_strokes_by_thinning(sketch, tracer, &st.trail_floor);
    }
    tracer.cover_trails = false;
    strokes = extract_strokes_by_thinning(sketch, tracer);
    st.line_strokes = int(strokes.size());
  } else {
    const bool fills = o.method == "fills";
    tracer.cover_trails = true;
    tracer.tip_retract_mm = fills ? o.tip_retract_brushes * o.brush_mm : 0.0;
    const double brush_px = o.brush_mm / sketch.mm_per_px;
    InkSplit split;
    if (fills) split = split_ink(sketch.ink, brush_px, o.mark_width_brushes, o.mark_max_elongation);
    else split.lines = sketch.ink, split.marks = cv::Mat::zeros(sketch.ink.size(), CV_8UC1);
    SketchRaster lines = sketch;
    lines.ink = split.lines;
    if (split.mark_count > 0) {
      cv::dilate(split.marks, tracer.keep_tips, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    }
    strokes = extract_strokes_by_thinning(lines, tracer, &st.trail_floor);
    st.line_strokes = int(strokes.size());
    st.trail_floor += std::size_t(split.mark_count);
    if (split.mark_count > 0) {
      MarkFillOptions fill = o.fill;
      fill.brush_mm = o.brush_mm;
      for (Stroke& s : fill_marks(split.marks, sketch, fill, &st.marks)) strokes.push_back(std::move(s));
    }
    st.fill_strokes = int(strokes.size()) - st.line_strokes;
  }
  if (stats) *stats = st;
  return strokes;
}

}  // namespace aisketch
