#include "planning/fidelity.hpp"

#include <opencv2/imgproc.hpp>

#include "planning/stroke_renderer.hpp"

namespace aisketch {

Fidelity measure_fidelity(const SketchRaster& sketch, const std::vector<Stroke>& strokes, double pen_width_mm,
                          int tol) {
  Fidelity f;
  const cv::Mat drawn =
      render_ink(strokes, RenderFrame{sketch.ink.size(), 1.0 / sketch.mm_per_px, sketch.origin_mm}, pen_width_mm);
  const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {2 * tol + 1, 2 * tol + 1});
  cv::Mat grown_drawn, grown_ink;
  cv::dilate(drawn, grown_drawn, k);
  cv::dilate(sketch.ink, grown_ink, k);
  const int ink = cv::countNonZero(sketch.ink), paint = cv::countNonZero(drawn);
  f.recall = ink > 0 ? double(cv::countNonZero(sketch.ink & grown_drawn)) / ink : 1.0;
  f.precision = paint > 0 ? double(cv::countNonZero(drawn & grown_ink)) / paint : 1.0;
  f.f_score = f.recall + f.precision > 0 ? 2 * f.recall * f.precision / (f.recall + f.precision) : 0.0;
  f.overlay = cv::Mat(sketch.ink.size(), CV_8UC3, cv::Scalar(255, 255, 255));
  f.overlay.setTo(cv::Scalar(170, 170, 170), sketch.ink);
  f.overlay.setTo(cv::Scalar(0, 0, 0), drawn & grown_ink);
  f.overlay.setTo(cv::Scalar(0, 0, 255), sketch.ink & ~grown_drawn);  // missed ink: red (BGR)
  f.overlay.setTo(cv::Scalar(255, 0, 0), drawn & ~grown_ink);         // extra ink: blue
  return f;
}

}  // namespace aisketch
