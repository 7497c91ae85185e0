#include "planning/mark_fill.hpp"

#include "planning/cgal_outlines.hpp"

#include <CGAL/create_offset_polygons_2.h>
#include <CGAL/create_straight_skeleton_from_polygon_with_holes_2.h>

#include <limits>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

using outlines::K;
using outlines::Polygon;
using outlines::PolygonWithHoles;
using Loop = std::vector<cv::Point2d>;  // closed, in sketch pixels (continuous, pixel centres at +0.5)

// Offset loops of one outline with its holes at the given distances inside; empty on failure.
std::optional<std::vector<std::vector<Loop>>> cgal_offsets(const PolygonWithHoles& pwh, const std::vector<double>& offsets) {
  const auto ss = CGAL::create_interior_straight_skeleton_2(pwh, K());
  if (!ss) return std::nullopt;
  std::vector<std::vector<Loop>> levels;
  for (const double d : offsets) {
    const auto polys = CGAL::create_offset_polygons_2<Polygon>(d, *ss, K());
    if (polys.empty()) break;
    std::vector<Loop> level;
    for (const auto& poly : polys) {
      Loop loop;
      for (auto v = poly->vertices_begin(); v != poly->vertices_end(); ++v) loop.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
      if (loop.size() >= 3) level.push_back(std::move(loop));
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

// The same on the raster: outlines of the distance-transform level sets.
std::vector<std::vector<Loop>> raster_offsets(const cv::Mat& dist, const std::vector<double>& offsets, double simplify_px) {
  std::vector<std::vector<Loop>> levels;
  for (const double d : offsets) {
    const cv::Mat inside = dist > d + 0.5;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(inside, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
    std::vector<Loop> level;
    for (const auto& c : contours) {
      std::vector<cv::Point> simple;
      cv::approxPolyDP(c, simple, simplify_px, true);
      Loop loop;
      for (const cv::Point& q : simple) loop.emplace_back(q.x + 0.5, q.y + 0.5);
      if (!loop.empty()) level.push_back(std::move(loop));
    }
    if (level.empty()) break;
    levels.push_back(std::move(level));
  }
  return levels;
}

// Whether a pen-down join from a to b stays inside the mark (every sample at least `depth` from paper).
bool join_inside(const cv::Mat& dist, cv::Point2d a, cv::Point2d b, double depth) {
  const double len = cv::norm(b - a);
  const int n = std::max(1, int(std::ceil(len / 0.5)));
  for (int i = 0; i <= n; ++i) {
    const cv::Point2d p = a + (b - a) * (double(i) / n);
    const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
    if (x < 0 || y < 0 || x >= dist.cols || y >= dist.rows || dist.at<float>(y, x) < depth) return false;
  }
  return true;
}

}  // namespace

std::vector<Stroke> fill_marks(const cv::Mat& marks, const SketchRaster& frame, const MarkFillOptions& o, MarkFillStats* stats,
                               const std::vector<Vec2>& entries_mm, std::vector<int>* entry_of_path) {
  CV_Assert(marks.type() == CV_8UC1);
  MarkFillStats st;
  std::vector<Stroke> out;
  const double brush_px = o.brush_mm / frame.mm_per_px, radius = 0.5 * brush_px, pitch = std::max(0.5, o.pitch_brushes * brush_px);
  cv::Mat labels, cc_stats, centroids;
  const int n = cv::connectedComponentsWithStats(marks, labels, cc_stats, centroids, 8, CV_32S);
  // Each entry belongs to the mark under it or within entry_reach_px of it.
  std::vector<int> entry_mark(entries_mm.size(), 0);
  const int reach = std::max(0, o.entry_reach_px);
  for (std::size_t e = 0; e < entries_mm.size(); ++e) {
    const Vec2 px = frame.mm_to_px(entries_mm[e]);
    for (int dy = -reach; dy <= reach && !entry_mark[e]; ++dy)
      for (int dx = -reach; dx <= reach && !entry_mark[e]; ++dx) {
        const int x = int(std::floor(px.x())) + dx, y = int(std::floor(px.y())) + dy;
        if (x >= 0 && y >= 0 && x < labels.cols && y < labels.rows) entry_mark[e] = labels.at<int>(y, x);
      }
  }
  for (int i = 1; i < n; ++i) {
    ++st.marks;
    const cv::Rect box(cc_stats.at<int>(i, cv::CC_STAT_LEFT), cc_stats.at<int>(i, cv::CC_STAT_TOP), cc_stats.at<int>(i, cv::CC_STAT_WIDTH),
                       cc_stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Rect roi = (box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, marks.cols, marks.rows);
    const cv::Mat comp = labels(roi) == i;
    cv::Mat dist;
    cv::distanceTransform(comp, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    double deepest = 0;
    cv::minMaxLoc(dist, nullptr, &deepest);
    // The first loop half a brush in (the traced outline runs through the rim pixels' centres), then
    // one pitch further each time, while some mark is left to cover.
    std::vector<double> offsets;
    for (double d = std::max(0.25, radius - 0.5); d < deepest; d += pitch) offsets.push_back(d);
    if (offsets.empty()) offsets.push_back(std::max(0.25, deepest * 0.5));

    std::vector<std::vector<Loop>> levels;
    std::vector<PolygonWithHoles> shapes;
    bool cgal_ok = outlines::component_outlines(comp, {o.simplify_px, 0.0}, shapes);
    for (std::size_t c = 0; c < shapes.size() && cgal_ok; ++c) {
      std::optional<std::vector<std::vector<Loop>>> got;
      try {
        got = cgal_offsets(shapes[c], offsets);
      } catch (const std::exception&) {
        got.reset();
      }
      if (!got) {
        cgal_ok = false;
        break;
      }
      for (std::size_t k = 0; k < got->size(); ++k) {
        if (levels.size() <= k) levels.resize(k + 1);
        for (auto& loop : (*got)[k]) levels[k].push_back(std::move(loop));
      }
    }
    if (!cgal_ok || levels.empty()) {
      ++st.raster_fallbacks;
      levels = raster_offsets(dist, offsets, o.simplify_px);
    }

    // Outside in: each loop joins the path at its point nearest to where the path stands, while the
    // join stays inside the mark; otherwise a new path starts.
    std::vector<Loop> loops;
    for (auto& level : levels)
      for (auto& loop : level) loops.push_back(std::move(loop));
    st.loops += int(loops.size());
    std::vector<bool> used(loops.size(), false);
    std::vector<std::vector<cv::Point2d>> paths;
    // With an entry, the first path starts on the outermost loop nearest to it.
    int entry = -1;
    for (std::size_t e = 0; e < entries_mm.size() && entry < 0; ++e)
      if (entry_mark[e] == i) entry = int(e);
    std::size_t first_loop = 0, first_vertex = 0;
    if (entry >= 0 && !loops.empty()) {
      const Vec2 px = frame.mm_to_px(entries_mm[std::size_t(entry)]);
      const cv::Point2d at(px.x() - roi.x, px.y() - roi.y);
      double best = std::numeric_limits<double>::infinity();
      const std::size_t outer = levels.empty() ? loops.size() : levels.front().size();
      for (std::size_t l = 0; l < outer; ++l)
        for (std::size_t v = 0; v < loops[l].size(); ++v)
          if (const double d = cv::norm(loops[l][v] - at); d < best) best = d, first_loop = l, first_vertex = v;
    }
    std::vector<int> path_entry;
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const std::size_t first = k == 0 ? first_loop : k == first_loop ? 0 : k;
      if (used[first]) continue;
      used[first] = true;
      const std::size_t start = k == 0 ? first_vertex : 0;
      std::vector<cv::Point2d> path;
      for (std::size_t j = 0; j <= loops[first].size(); ++j) path.push_back(loops[first][(start + j) % loops[first].size()]);
      path_entry.push_back(k == 0 ? entry : -1);
      for (;;) {
        const cv::Point2d at = path.back();
        double best = std::numeric_limits<double>::infinity();
        std::size_t best_loop = 0, best_vertex = 0;
        for (std::size_t l = 0; l < loops.size(); ++l) {
          if (used[l]) continue;
          for (std::size_t v = 0; v < loops[l].size(); ++v) {
            const double d = cv::norm(loops[l][v] - at);
            if (d < best) best = d, best_loop = l, best_vertex = v;
          }
        }
        if (!std::isfinite(best) || !join_inside(dist, at, loops[best_loop][best_vertex], std::max(0.5, radius - 1.0))) break;
        used[best_loop] = true;
        const Loop& l = loops[best_loop];
        for (std::size_t step = 0; step <= l.size(); ++step) path.push_back(l[(best_vertex + step) % l.size()]);
      }
      paths.push_back(std::move(path));
    }
    for (std::size_t p = 0; p < paths.size(); ++p) {
      const auto& path = paths[p];
      if (entry_of_path) entry_of_path->push_back(path_entry[p]);
      Stroke s;
      s.kind = StrokeKind::Fill;
      for (const cv::Point2d& q : path) s.points.push_back(frame.px_to_mm(Vec2(q.x + roi.x, q.y + roi.y)));
      out.push_back(std::move(s));
      ++st.paths;
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace aisketch
