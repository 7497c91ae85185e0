#include "planning/stroke_importance.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace aisketch {

namespace {

double rank_weight(StrokeRank r) {
  switch (r) {
    case StrokeRank::Background: return 0.02;  // a backdrop edge 100 mm long scores as 8 mm of texture
    case StrokeRank::Texture: return 0.25;
    case StrokeRank::Outline: return 1.0;
    case StrokeRank::Contour: return 2.0;
    case StrokeRank::Feature: return 4.0;
    case StrokeRank::Unknown: break;
  }
  return 1.0;
}

// Points every ~0.5 mm along the stroke (its vertices and between them).
template <class F>
void for_each_sample(const Stroke& s, F&& f) {
  if (s.points.empty()) return;
  f(s.points.front());
  const std::size_t n = s.points.size();
  const std::size_t segments = s.closed && n > 2 ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const Vec2 a = s.points[i], b = s.points[(i + 1) % n];
    const int steps = std::max(1, int(std::ceil((b - a).norm() / 0.5)));
    for (int k = 1; k <= steps; ++k) f(a + (b - a) * (double(k) / steps));
  }
}

}  // namespace

StrokeRank stroke_rank(const Stroke& stroke, const SketchRaster& frame, const cv::Mat& ranks) {
  if (ranks.empty()) return StrokeRank::Unknown;
  CV_Assert(ranks.type() == CV_8UC1);
  std::array<int, kStrokeRankCount> votes{};
  for_each_sample(stroke, [&](const Vec2& p) {
    const Vec2 px = frame.mm_to_px(p);
    const int x = int(std::floor(px.x())), y = int(std::floor(px.y()));
    const int r = x >= 0 && y >= 0 && x < ranks.cols && y < ranks.rows
                      ? std::min<int>(ranks.at<uint8_t>(y, x), kStrokeRankCount - 1)
                      : 0;
    ++votes[std::size_t(r)];
  });
  int best = 0;
  for (int r = 1; r < kStrokeRankCount; ++r)
    if (votes[std::size_t(r)] >= votes[std::size_t(best)] && votes[std::size_t(r)] > 0) best = r;
  return StrokeRank(best);
}

std::vector<StrokeImportance> stroke_importance(const std::vector<Stroke>& strokes,
                                                const std::optional<SketchRaster>& frame, const cv::Mat& ranks) {
  std::vector<StrokeImportance> out(strokes.size());
  // The centre of the drawing: its strokes' points weighted by length; the radius: the farthest point.
  Vec2 centre(0, 0);
  double total = 0;
  for (const Stroke& s : strokes) {
    const double len = std::max(s.length(), 1e-9);
    Vec2 mean(0, 0);
    for (const Vec2& p : s.points) mean += p;
    if (!s.points.empty()) centre += mean / double(s.points.size()) * len, total += len;
  }
  if (total > 0) centre /= total;
  double radius = 1e-9;
  for (const Stroke& s : strokes)
    for (const Vec2& p : s.points) radius = std::max(radius, (p - centre).norm());
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    StrokeImportance& imp = out[i];
    imp.rank = frame ? stroke_rank(s, *frame, ranks) : StrokeRank::Unknown;
    imp.essential = imp.rank == StrokeRank::Feature;
    double nearest = radius;
    for (const Vec2& p : s.points) nearest = std::min(nearest, (p - centre).norm());
    const double centrality = 1.0 / (1.0 + (nearest / radius) * (nearest / radius));
    imp.score = s.length() * rank_weight(imp.rank) * centrality;
  }
  return out;
}

}  // namespace aisketch
