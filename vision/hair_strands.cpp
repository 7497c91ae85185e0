#include "vision/hair_strands.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "core/named_enum.hpp"
#include "vision/structure_tensor.hpp"

namespace aisketch {

const std::vector<std::string>& hair_source_names() {
  static const std::vector<std::string> names = {"network", "strands", "traced"};
  return names;
}

HairSource parse_hair_source(const std::string& name) {
  return parse_named<HairSource, InputError>(name, hair_source_names(), "--hair-from");
}

std::string to_string(HairSource source) { return hair_source_names()[std::size_t(source)]; }

namespace {

constexpr double kPi = 3.14159265358979323846;

// The photo's line field: per pixel the unit direction of least change (dx, dy) and its coherence.
struct Field {
  cv::Mat dx, dy, coherence;  // CV_32F
};

Field orientation_field(const cv::Mat& gray, double sigma) {
  const StructureTensor t = structure_tensor(gray, sigma);
  const cv::Mat &jxx = t.xx, &jxy = t.xy, &jyy = t.yy;
  Field f{cv::Mat(gray.size(), CV_32F), cv::Mat(gray.size(), CV_32F), cv::Mat(gray.size(), CV_32F)};
  // Gray is 0..1, so a flat patch's tensor is near 0; the floor keeps its coherence near 0 too.
  constexpr float kFloor = 1e-3f;
  for (int y = 0; y < gray.rows; ++y) {
    const float *a = jxx.ptr<float>(y), *b = jxy.ptr<float>(y), *c = jyy.ptr<float>(y);
    float *dx = f.dx.ptr<float>(y), *dy = f.dy.ptr<float>(y), *co = f.coherence.ptr<float>(y);
    for (int x = 0; x < gray.cols; ++x) {
      const float diff = a[x] - c[x], off = 2 * b[x];
      const float spread = std::sqrt(diff * diff + off * off);
      co[x] = spread / (a[x] + c[x] + kFloor);
      const float phi = 0.5f * std::atan2(off, diff);  // the gradient's main direction
      dx[x] = -std::sin(phi);
      dy[x] = std::cos(phi);
    }
  }
  return f;
}

// Strand points on a grid of cells, to ask whether any lies within a radius.
class PointGrid {
 public:
  PointGrid(cv::Size size, double cell) : cell_(std::max(1.0, cell)) {
    cols_ = int(std::ceil(size.width / cell_)) + 1;
    rows_ = int(std::ceil(size.height / cell_)) + 1;
    cells_.resize(std::size_t(cols_) * std::size_t(rows_));
  }

  void add(const cv::Point2f& p) { cells_[cell_of(p)].push_back(p); }

  // Whether a point lies within r of p.
  bool near(const cv::Point2f& p, double r) const {
    const int cx = int(p.x / cell_), cy = int(p.y / cell_), reach = int(std::ceil(r / cell_));
    const float r2 = float(r * r);
    for (int y = std::max(0, cy - reach); y <= std::min(rows_ - 1, cy + reach); ++y)
      for (int x = std::max(0, cx - reach); x <= std::min(cols_ - 1, cx + reach); ++x)
        for (const cv::Point2f& e : cells_[std::size_t(y) * std::size_t(cols_) + std::size_t(x)]) {
          const cv::Point2f d = e - p;
          if (d.dot(d) < r2) return true;
        }
    return false;
  }

 private:
  std::size_t cell_of(const cv::Point2f& p) const {
    const int x = std::clamp(int(p.x / cell_), 0, cols_ - 1), y = std::clamp(int(p.y / cell_), 0, rows_ - 1);
    return std::size_t(y) * std::size_t(cols_) + std::size_t(x);
  }

  double cell_;
  int cols_ = 0, rows_ = 0;
  std::vector<std::vector<cv::Point2f>> cells_;
};

class Tracer {
 public:
  Tracer(const Field& field, const cv::Mat& inside, const cv::Mat& separation, const cv::Mat& ink_distance,
         const HairStrandOptions& o)
      : f_(field),
        inside_(inside),
        sep_(separation),
        ink_(ink_distance),
        o_(o),
        grid_(inside.size(), o.min_separation_px * o.stop_ratio),
        cos_turn_(float(std::cos(o.max_turn_deg * kPi / 180.0))) {}

  bool free_for_seed(const cv::Point& p) const {
    const float s = sep_.at<float>(p);
    if (f_.coherence.at<float>(p) < o_.min_coherence) return false;
    if (!ink_.empty() && ink_.at<float>(p) < s) return false;
    return !grid_.near(cv::Point2f(p), s);
  }

  // Both ways from the seed; kept (and added to the grid) when long enough.
  bool trace(const cv::Point& seed, Strand& out) {
    const cv::Point2f start(float(seed.x), float(seed.y));
    const cv::Point2f d0(f_.dx.at<float>(seed), f_.dy.at<float>(seed));
    Strand forward = half(start, d0), backward = half(start, -d0);
    out.assign(backward.rbegin(), backward.rend());
    out.push_back(start);
    out.insert(out.end(), forward.begin(), forward.end());
    if (double(out.size() - 1) < o_.min_length_px) return false;
    for (const cv::Point2f& p : out) grid_.add(p);
    return true;
  }

 private:
  bool in(const cv::Point2f& p) const {
    const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
    return x >= 0 && y >= 0 && x < inside_.cols && y < inside_.rows && inside_.at<uchar>(y, x);
  }

  cv::Point2f direction(const cv::Point2f& p, const cv::Point2f& along) const {
    const cv::Point q(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::Point2f d(f_.dx.at<float>(q), f_.dy.at<float>(q));
    return d.dot(along) < 0 ? -d : d;  // a line field: the sign follows the way already taken
  }

  Strand half(cv::Point2f p, cv::Point2f d) const {
    Strand pts;
    const int limit = int(o_.max_length_px / 2);
    // The stretch just traced may lie within the stop distance of its own points: skip that many.
    const int skip = int(std::ceil(2 * o_.max_separation_px));
    while (int(pts.size()) < limit) {
      const cv::Point2f mid = p + 0.5f * direction(p, d);
      if (!in(mid)) break;
      const cv::Point2f d2 = direction(mid, d);
      if (d2.dot(d) < cos_turn_) break;
      const cv::Point2f q = p + d2;
      if (!in(q)) break;
      const cv::Point qi(int(std::lround(q.x)), int(std::lround(q.y)));
      if (f_.coherence.at<float>(qi) < o_.min_coherence) break;
      const double stop = o_.stop_ratio * sep_.at<float>(qi);
      if (!ink_.empty() && ink_.at<float>(qi) < stop) break;
      if (grid_.near(q, stop)) break;
      // Its own earlier points (a strand that curls back): compared by brute force, strands are short.
      bool curls = false;
      for (int i = 0; i + skip < int(pts.size()) && !curls; ++i) {
        const cv::Point2f e = pts[std::size_t(i)] - q;
        curls = e.dot(e) < stop * stop;
      }
      if (curls) break;
      pts.push_back(q);
      p = q;
      d = d2;
    }
    return pts;
  }

  const Field& f_;
  const cv::Mat &inside_, &sep_, &ink_;
  const HairStrandOptions& o_;
  PointGrid grid_;
  float cos_turn_;
};

bool valid_options(const HairStrandOptions& o) {
  return o.tensor_sigma_px > 0 && o.min_separation_px >= 1 && o.max_separation_px >= o.min_separation_px &&
         o.stop_ratio > 0 && o.stop_ratio <= 1 && o.min_length_px >= 1 && o.max_length_px >= o.min_length_px &&
         o.max_turn_deg > 0 && o.inset_px >= 0 && o.outline_band_px >= 0 && o.line_px >= 1;
}

}  // namespace

std::vector<Strand> trace_hair_strands(const cv::Mat& aligned_bgr, const cv::Mat& hair, const cv::Mat& sketch,
                                       const HairStrandOptions& o) {
  if (aligned_bgr.empty() || aligned_bgr.type() != CV_8UC3 || hair.type() != CV_8UC1 ||
      hair.size() != aligned_bgr.size() || !valid_options(o))
    return {};
  if (!sketch.empty() && (sketch.type() != CV_8UC1 || sketch.size() != aligned_bgr.size())) return {};
  cv::Mat inside;
  if (o.inset_px > 0)
    cv::erode(hair, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * o.inset_px + 1, 2 * o.inset_px + 1}));
  else
    inside = hair.clone();
  if (cv::countNonZero(inside) == 0) return {};

  cv::Mat gray;
  cv::cvtColor(aligned_bgr, gray, cv::COLOR_BGR2GRAY);
  gray.convertTo(gray, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(gray, gray, {0, 0}, 1.0);
  const Field field = orientation_field(gray, o.tensor_sigma_px);

  // Separation from the hair's local darkness, ranked within this hair (5th to 95th percentile), so a
  // blond and a black head are both drawn with dense strands where they are darkest.
  cv::Mat local;
  cv::GaussianBlur(gray, local, {0, 0}, 8.0);
  std::vector<float> values;
  for (int y = 0; y < inside.rows; ++y)
    for (int x = 0; x < inside.cols; ++x)
      if (inside.at<uchar>(y, x)) values.push_back(local.at<float>(y, x));
  std::sort(values.begin(), values.end());
  const float lo = values[values.size() / 20], hi = values[values.size() * 19 / 20];
  cv::Mat separation(gray.size(), CV_32F);
  for (int y = 0; y < gray.rows; ++y)
    for (int x = 0; x < gray.cols; ++x) {
      const float t = hi > lo ? std::clamp((local.at<float>(y, x) - lo) / (hi - lo), 0.0f, 1.0f) : 0.5f;
      separation.at<float>(y, x) = float(o.min_separation_px + (o.max_separation_px - o.min_separation_px) * t);
    }

  cv::Mat ink_distance;
  if (!sketch.empty()) {
    const cv::Mat paper = sketch != 0;  // 255 where there is no ink
    if (cv::countNonZero(paper) < paper.rows * paper.cols) cv::distanceTransform(paper, ink_distance, cv::DIST_L2, 3);
  }

  // Seeds on a grid, the most directed first, so the long clear strands are laid before the rest.
  struct Seed {
    cv::Point p;
    float coherence;
  };
  std::vector<Seed> seeds;
  const int step = std::max(1, int(o.min_separation_px / 2));
  for (int y = step / 2; y < inside.rows; y += step)
    for (int x = step / 2; x < inside.cols; x += step)
      if (inside.at<uchar>(y, x) && field.coherence.at<float>(y, x) >= o.min_coherence)
        seeds.push_back({{x, y}, field.coherence.at<float>(y, x)});
  std::stable_sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.coherence > b.coherence; });

  Tracer tracer(field, inside, separation, ink_distance, o);
  std::vector<Strand> strands;
  Strand s;
  for (const Seed& seed : seeds)
    if (tracer.free_for_seed(seed.p) && tracer.trace(seed.p, s)) strands.push_back(s);
  return strands;
}

HairStrandStats draw_hair_strands(cv::Mat& sketch, const cv::Mat& aligned_bgr, const cv::Mat& hair, HairSource mode,
                                  const HairStrandOptions& o) {
  HairStrandStats stats;
  if (mode == HairSource::network || sketch.empty() || sketch.type() != CV_8UC1 || sketch.size() != hair.size() ||
      hair.type() != CV_8UC1 || aligned_bgr.size() != sketch.size() || !valid_options(o))
    return stats;
  if (mode == HairSource::traced) {
    cv::Mat inner;
    const int k = 2 * o.outline_band_px + 1;
    cv::erode(hair, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    const cv::Mat cleared = inner & (sketch == 0);
    stats.cleared_px = cv::countNonZero(cleared);
    sketch.setTo(255, cleared);
  }
  const std::vector<Strand> strands = trace_hair_strands(aligned_bgr, hair, sketch, o);
  constexpr int kShift = 4;  // sub-pixel points for polylines
  for (const Strand& strand : strands) {
    std::vector<cv::Point> pts;
    pts.reserve(strand.size());
    for (const cv::Point2f& p : strand)
      pts.emplace_back(int(std::lround(p.x * (1 << kShift))), int(std::lround(p.y * (1 << kShift))));
    cv::polylines(sketch, std::vector<std::vector<cv::Point>>{pts}, false, cv::Scalar(0), o.line_px, cv::LINE_8,
                  kShift);
    ++stats.strands;
    stats.length_px += double(strand.size() - 1);
  }
  return stats;
}

}  // namespace aisketch
