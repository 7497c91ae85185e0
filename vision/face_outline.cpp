#include "vision/face_outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"

namespace aisketch {

namespace {

struct Sample {
  cv::Point2d at, normal;  // on the landmark polyline; unit normal pointing out of the face
};

// The landmark polyline first..last resampled every `step` px, with outward normals.
std::vector<Sample> jaw_samples(const FaceLandmarks& lm, const OutlineOptions& o) {
  std::vector<cv::Point2d> poly;
  for (int k = std::clamp(o.first_landmark, 0, 16); k <= std::clamp(o.last_landmark, 0, 16); ++k)
    poly.push_back(lm.points[std::size_t(k)]);
  std::vector<cv::Point2d> pts;
  for (std::size_t k = 0; k + 1 < poly.size(); ++k) {
    const cv::Point2d d = poly[k + 1] - poly[k];
    const double len = std::hypot(d.x, d.y);
    const int n = std::max(1, int(std::ceil(len / std::max(0.5, o.step_px))));
    for (int i = 0; i < n; ++i) pts.push_back(poly[k] + d * (double(i) / n));
  }
  if (!poly.empty()) pts.push_back(poly.back());
  const cv::Point2d centre = lm.points[30];  // the nose tip: inside the face
  std::vector<Sample> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const cv::Point2d a = pts[i == 0 ? 0 : i - 1], b = pts[std::min(i + 1, pts.size() - 1)];
    cv::Point2d t = b - a;
    const double len = std::hypot(t.x, t.y);
    if (len < 1e-9) continue;
    t *= 1.0 / len;
    cv::Point2d n(-t.y, t.x);
    if ((pts[i] - centre).dot(n) < 0) n = -n;
    out.push_back({pts[i], n});
  }
  return out;
}

double bilinear(const cv::Mat& f, cv::Point2d p) {
  if (f.cols < 2 || f.rows < 2) return 0.0;
  const double x = std::clamp(p.x, 0.0, double(f.cols - 1)), y = std::clamp(p.y, 0.0, double(f.rows - 1));
  const int x0 = std::min(int(x), f.cols - 2), y0 = std::min(int(y), f.rows - 2);
  const double fx = x - x0, fy = y - y0;
  return (1 - fy) * ((1 - fx) * f.at<float>(y0, x0) + fx * f.at<float>(y0, x0 + 1)) +
         fy * ((1 - fx) * f.at<float>(y0 + 1, x0) + fx * f.at<float>(y0 + 1, x0 + 1));
}

}  // namespace

std::vector<cv::Point2d> snapped_jaw(const cv::Mat& aligned_bgr, const FaceLandmarks& lm, const OutlineOptions& o) {
  const std::vector<Sample> samples = jaw_samples(lm, o);
  if (samples.empty() || aligned_bgr.empty()) return {};
  cv::Mat gray;
  if (aligned_bgr.channels() == 3)
    cv::cvtColor(aligned_bgr, gray, cv::COLOR_BGR2GRAY);
  else
    gray = aligned_bgr;
  gray.convertTo(gray, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(gray, gray, {0, 0}, 1.5);
  cv::Mat gx, gy;
  cv::Sobel(gray, gx, CV_32F, 1, 0, 3);
  cv::Sobel(gray, gy, CV_32F, 0, 1, 3);

  const double face_width = cv::norm(lm.points[16] - lm.points[0]);
  const int R = std::max(1, int(std::lround(o.search_share * face_width)));
  const int labels = 2 * R + 1;
  const std::size_t n = samples.size();
  // Edge strength across the contour at every sample and offset, scaled by its 95th percentile.
  std::vector<double> edge(n * std::size_t(labels));
  for (std::size_t i = 0; i < n; ++i)
    for (int l = 0; l < labels; ++l) {
      const cv::Point2d p = samples[i].at + samples[i].normal * double(l - R);
      edge[i * std::size_t(labels) + std::size_t(l)] =
          std::abs(bilinear(gx, p) * samples[i].normal.x + bilinear(gy, p) * samples[i].normal.y);
    }
  std::vector<double> sorted = edge;
  const std::size_t q = std::min(sorted.size() - 1, std::size_t(0.95 * double(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + long(q), sorted.end());
  const double scale = sorted[q] > 1e-9 ? 1.0 / sorted[q] : 0.0;

  // Viterbi over offsets: unary −edge + prior, pairwise smoothness.
  auto unary = [&](std::size_t i, int l) {
    const double s = double(l - R) / R;
    return -std::min(1.0, edge[i * std::size_t(labels) + std::size_t(l)] * scale) + o.prior_weight * s * s;
  };
  const std::size_t label_count = std::size_t(labels);
  std::vector<double> cost(label_count), next(label_count);
  std::vector<int> back(n * std::size_t(labels), 0);
  for (int l = 0; l < labels; ++l) cost[std::size_t(l)] = unary(0, l);
  for (std::size_t i = 1; i < n; ++i) {
    for (int l = 0; l < labels; ++l) {
      double best = std::numeric_limits<double>::infinity();
      int arg = l;
      for (int m = 0; m < labels; ++m) {
        const double c = cost[std::size_t(m)] + o.smooth_weight * std::abs(l - m);
        if (c < best) best = c, arg = m;
      }
      next[std::size_t(l)] = best + unary(i, l);
      back[i * std::size_t(labels) + std::size_t(l)] = arg;
    }
    std::swap(cost, next);
  }
  int l = int(std::min_element(cost.begin(), cost.end()) - cost.begin());
  std::vector<cv::Point2d> out(n);
  for (std::size_t i = n; i-- > 0;) {
    out[i] = samples[i].at + samples[i].normal * double(l - R);
    l = back[i * std::size_t(labels) + std::size_t(l)];
  }
  return out;
}

OutlineClosing close_face_outline(cv::Mat& sketch, const cv::Mat& aligned_bgr, const cv::Mat& classes,
                                  const FaceLandmarks& lm, const OutlineOptions& o) {
  OutlineClosing r;
  const std::vector<cv::Point2d> contour = snapped_jaw(aligned_bgr, lm, o);
  if (contour.size() < 2 || sketch.empty()) return r;
  // Distance of every pixel to the sketch's nearest ink.
  cv::Mat paper = sketch > 127, dist;
  cv::distanceTransform(paper, dist, cv::DIST_L2, 3);
  const cv::Rect frame(0, 0, sketch.cols, sketch.rows);
  std::vector<char> open(contour.size(), 0);
  int covered = 0;
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const cv::Point p(int(std::lround(contour[i].x)), int(std::lround(contour[i].y)));
    if (!frame.contains(p)) continue;
    if (dist.at<float>(p) <= o.covered_px) {
      ++covered;
      continue;
    }
    const bool hair = !classes.empty() && classes.size() == sketch.size() && classes.at<uint8_t>(p) == kHair;
    open[i] = hair ? 0 : 1;
  }
  r.covered_share = double(covered) / double(contour.size());
  const int thickness = std::max(1, int(std::lround(o.thickness_share * sketch.cols)));
  for (std::size_t i = 0; i < contour.size();) {
    if (!open[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < contour.size() && open[j]) ++j;
    if (int(j - i) >= o.min_gap_samples) {
      // From the last drawn sample before the gap to the first after it, so the line joins the ink.
      std::vector<cv::Point> line;
      for (std::size_t k = i == 0 ? 0 : i - 1; k <= std::min(j, contour.size() - 1); ++k)
        line.emplace_back(int(std::lround(contour[k].x)), int(std::lround(contour[k].y)));
      cv::polylines(sketch, std::vector<std::vector<cv::Point>>{line}, false, cv::Scalar(0), thickness, cv::LINE_8);
      for (std::size_t k = 1; k < line.size(); ++k) r.drawn_px += cv::norm(line[k] - line[k - 1]);
      ++r.gaps;
    }
    i = j;
  }
  return r;
}

}  // namespace aisketch
