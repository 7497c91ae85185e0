#include "planning/stroke_renderer.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing

cv::Point to_px(const Vec2& mm, const RenderFrame& f) {
  const Vec2 p = (mm - f.origin_mm) * f.px_per_mm * double(1 << kShift);
  return {int(std::lround(p.x())), int(std::lround(p.y()))};
}

void draw_polyline(cv::Mat& img, const std::vector<Vec2>& pts, bool closed, const RenderFrame& f,
                   const cv::Scalar& colour, int thickness, int line_type) {
  if (pts.empty()) return;
  std::vector<cv::Point> px;
  px.reserve(pts.size());
  for (const Vec2& p : pts) px.push_back(to_px(p, f));
  if (px.size() == 1) {
    cv::circle(img, px[0], std::max(1, thickness / 2) << kShift, colour, cv::FILLED, line_type, kShift);
    return;
  }
  cv::polylines(img, std::vector<std::vector<cv::Point>>{px}, closed, colour, thickness, line_type, kShift);
}

int brush_px(double width_mm, double px_per_mm) { return std::max(1, int(std::lround(width_mm * px_per_mm))); }

}  // namespace

cv::Mat render_ink(const std::vector<Stroke>& strokes, const RenderFrame& frame, double width_mm) {
  cv::Mat ink(frame.size, CV_8UC1, cv::Scalar(0));
  const int t = brush_px(width_mm, frame.px_per_mm);
  for (const Stroke& s : strokes) draw_polyline(ink, s.points, s.closed, frame, cv::Scalar(255), t, cv::LINE_8);
  return ink;
}

cv::Mat render_plan_preview(const Plan& plan, double paper_width_mm, double paper_height_mm, double width_mm,
                            double px_per_mm) {
  RenderFrame f{cv::Size(int(std::ceil(paper_width_mm * px_per_mm)), int(std::ceil(paper_height_mm * px_per_mm))),
                px_per_mm,
                {0, 0}};
  cv::Mat img(f.size, CV_8UC3, cv::Scalar(255, 255, 255));
  const int t = brush_px(width_mm, px_per_mm);
  for (const PenUpMove& m : plan.moves) {
    std::vector<Vec2> path{m.from};
    for (const Vec3& v : m.via) path.push_back(v.head<2>());
    path.push_back(m.to);
    draw_polyline(img, path, false, f, cv::Scalar(235, 200, 170), 1, cv::LINE_AA);
  }
  for (const PlanStep& step : plan.steps)
    draw_polyline(img, plan.drawn_points(step), false, f, cv::Scalar(0, 0, 0), t, cv::LINE_AA);
  cv::rectangle(img, cv::Rect(0, 0, f.size.width, f.size.height), cv::Scalar(200, 200, 200), 1);
  return img;
}

}  // namespace aisketch
