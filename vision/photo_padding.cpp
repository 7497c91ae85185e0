#include "vision/photo_padding.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

// Least-squares line r = a + b·i through the points (first + j, r[j]) kept, after dropping the
// worst fifth twice.
struct Line {
  double a = 0, b = 0;
  double at(double i) const { return a + b * i; }
};

Line robust_line(const std::vector<double>& r, int first = 0) {
  std::vector<int> keep(r.size());
  std::iota(keep.begin(), keep.end(), 0);
  Line l;
  for (int round = 0; round < 3; ++round) {
    double n = 0, si = 0, sr = 0, sii = 0, sir = 0;
    for (int j : keep) {
      const double i = first + j;
      n += 1, si += i, sr += r[std::size_t(j)], sii += i * i, sir += i * r[std::size_t(j)];
    }
    const double det = n * sii - si * si;
    l.b = std::abs(det) > 1e-9 ? (n * sir - si * sr) / det : 0.0;
    l.a = n > 0 ? (sr - l.b * si) / n : 0.0;
    std::sort(keep.begin(), keep.end(), [&](int x, int y) {
      return std::abs(r[std::size_t(x)] - l.at(first + x)) < std::abs(r[std::size_t(y)] - l.at(first + y));
    });
    keep.resize(std::max<std::size_t>(2, keep.size() * 4 / 5));
  }
  return l;
}

// The edge of the padding on each scan line: one straight line, or two that meet (a frame's side
// and a rotation's wedge together). Empty when no such edge fits enough of the runs.
struct Edge {
  Line first, second;
  int split = -1;  // lines from `split` on follow `second`; -1: one line
  double at(int i) const { return split >= 0 && i >= split ? second.at(i) : first.at(i); }
};

int fitted_lines(const std::vector<double>& run, const Edge& e, double residual) {
  int n = 0;
  for (int i = 0; i < int(run.size()); ++i) n += std::abs(run[std::size_t(i)] - e.at(i)) <= residual;
  return n;
}

std::optional<Edge> padding_edge(const std::vector<double>& run, const PaddingOptions& o) {
  const int n = int(run.size());
  Edge best{robust_line(run), {}, -1};
  int best_fit = fitted_lines(run, best, o.fit_residual_px);
  if (best_fit < o.min_fit_share * n)
    for (int k = n / 10; k < n - n / 10; k += 4) {
      const Edge e{robust_line({run.begin(), run.begin() + k}), robust_line({run.begin() + k, run.end()}, k), k};
      if (std::abs(e.first.at(k) - e.second.at(k)) > 2 * o.fit_residual_px) continue;  // the two must meet
      const int fit = fitted_lines(run, e, o.fit_residual_px);
      if (fit > best_fit) best = e, best_fit = fit;
    }
  if (best_fit < o.min_fit_share * n) return std::nullopt;
  return best;
}

// The padding of one side of `flat` (255 = flat pixel), the picture turned so that side is the left:
// per row, the run of flat pixels from column 0.
cv::Mat left_side_padding(const cv::Mat& flat, const PaddingOptions& o) {
  std::vector<double> run(std::size_t(flat.rows));
  for (int y = 0; y < flat.rows; ++y) {
    const uint8_t* p = flat.ptr<uint8_t>(y);
    int x = 0;
    while (x < flat.cols && p[x]) ++x;
    run[std::size_t(y)] = x;
  }
  cv::Mat out = cv::Mat::zeros(flat.size(), CV_8UC1);
  if (*std::max_element(run.begin(), run.end()) == 0) return out;
  const std::optional<Edge> edge = padding_edge(run, o);
  if (!edge) return out;
  for (int y = 0; y < flat.rows; ++y) {
    const double at = edge->at(y);
    if (at <= 0.5) continue;  // the edge leaves the picture: no padding on this row
    const int to = std::min(flat.cols, int(std::lround(at)) + o.edge_ring_px);
    out.row(y).colRange(0, to).setTo(255);
  }
  if (cv::countNonZero(out) > o.max_side_share * double(out.total()))
    out.setTo(0);  // a backdrop above a small figure, not a frame
  return out;
}

cv::Mat padding_of(const cv::Mat& flat, const PaddingOptions& o) {
  cv::Mat all = cv::Mat::zeros(flat.size(), CV_8UC1);
  // Left, bottom, right, top: turned so the side is on the left, scanned, turned back.
  const int turns[4][2] = {{-1, -1},
                           {cv::ROTATE_90_CLOCKWISE, cv::ROTATE_90_COUNTERCLOCKWISE},
                           {cv::ROTATE_180, cv::ROTATE_180},
                           {cv::ROTATE_90_COUNTERCLOCKWISE, cv::ROTATE_90_CLOCKWISE}};
  for (const auto& t : turns) {
    cv::Mat turned, side;
    if (t[0] >= 0)
      cv::rotate(flat, turned, t[0]);
    else
      turned = flat;
    side = left_side_padding(turned, o);
    if (t[1] >= 0) cv::rotate(side, side, t[1]);
    all |= side;
  }
  return all;
}

}  // namespace

cv::Mat photo_padding(const cv::Mat& bgr, const PaddingOptions& o) {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat lo, hi;
  cv::inRange(bgr, cv::Scalar::all(0), cv::Scalar::all(o.flat_tolerance), lo);
  cv::inRange(bgr, cv::Scalar::all(255 - o.flat_tolerance), cv::Scalar::all(255), hi);
  cv::Mat best = cv::Mat::zeros(bgr.size(), CV_8UC1);
  for (const cv::Mat& flat : {lo, hi}) {
    const cv::Mat padding = padding_of(flat, o);
    if (cv::countNonZero(padding) > cv::countNonZero(best)) best = padding;
  }
  if (cv::countNonZero(best) < o.min_share * double(best.total())) best.setTo(0);
  return best;
}

cv::Mat fill_photo_padding(const cv::Mat& bgr, const PaddingOptions& o, int* filled) {
  const cv::Mat padding = photo_padding(bgr, o);
  const int n = cv::countNonZero(padding);
  if (filled) *filled = n;
  if (n == 0 || n == int(padding.total())) return bgr;
  // The label of each pixel's nearest non-padding pixel, then that pixel's colour.
  cv::Mat dist, labels;
  cv::distanceTransform(padding, dist, labels, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_PIXEL);
  std::vector<cv::Vec3b> colour_of(std::size_t(padding.total()) + 1);
  for (int y = 0; y < padding.rows; ++y)
    for (int x = 0; x < padding.cols; ++x)
      if (!padding.at<uint8_t>(y, x)) colour_of[std::size_t(labels.at<int>(y, x))] = bgr.at<cv::Vec3b>(y, x);
  cv::Mat nearest = bgr.clone();
  for (int y = 0; y < padding.rows; ++y)
    for (int x = 0; x < padding.cols; ++x)
      if (padding.at<uint8_t>(y, x)) nearest.at<cv::Vec3b>(y, x) = colour_of[std::size_t(labels.at<int>(y, x))];
  // Nearest pixels repeat the detail along the edge as streaks, which would be drawn: blur them away.
  cv::Mat smooth, out = bgr.clone();
  cv::GaussianBlur(nearest, smooth, {0, 0}, o.fill_blur_px);
  smooth.copyTo(out, padding);
  return out;
}

}  // namespace aisketch
