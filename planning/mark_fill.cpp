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
std::optional<std::vector<std::vector<Loop>>> cgal_offsets(const PolygonWithHoles& pwh,
                                                           const std::vector<double>& offsets) {
  const auto ss = CGAL::create_interior_straight_skeleton_2(pwh, K());
  if (!ss) return std::nullopt;
  std::vector<std::vector<Loop>> levels;
  for (const double d : offsets) {
    const auto polys = CGAL::create_offset_polygons_2<Polygon>(d, *ss, K());
    if (polys.empty()) break;
    std::vector<Loop> level;
    for (const auto& poly : polys) {
      Loop loop;
      for (auto v = poly->vertices_begin(); v != poly->vertices_end(); ++v)
        loop.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
      if (loop.size() >= 3) level.push_back(std::move(loop));
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

// The same on the raster: outlines of the distance-transform level sets.
std::vector<std::vector<Loop>> raster_offsets(const cv::Mat& dist, const std::vector<double>& offsets,
                                              double simplify_px) {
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

// The mark (component label) each entry belongs to: the one under it or within entry_reach_px of it; 0 for none.
std::vector<int> marks_of_entries(const cv::Mat& labels, const SketchRaster& frame, const std::vector<Vec2>& entries_mm,
                                  int entry_reach_px) {
  std::vector<int> entry_mark(entries_mm.size(), 0);
  const int reach = std::max(0, entry_reach_px);
  for (std::size_t e = 0; e < entries_mm.size(); ++e) {
    const Vec2 px = frame.mm_to_px(entries_mm[e]);
    for (int dy = -reach; dy <= reach && !entry_mark[e]; ++dy)
      for (int dx = -reach; dx <= reach && !entry_mark[e]; ++dx) {
        const int x = int(std::floor(px.x())) + dx, y = int(std::floor(px.y())) + dy;
        if (x >= 0 && y >= 0 && x < labels.cols && y < labels.rows) entry_mark[e] = labels.at<int>(y, x);
      }
  }
  return entry_mark;
}

// The loop distances inside a mark: the first half a brush in (the traced outline runs through the rim
// pixels' centres), then one pitch further each time, while some mark is left to cover.
std::vector<double> loop_offsets(double radius_px, double pitch_px, double deepest_px) {
  std::vector<double> offsets;
  for (double d = std::max(0.25, radius_px - 0.5); d < deepest_px; d += pitch_px) offsets.push_back(d);
  if (offsets.empty()) offsets.push_back(std::max(0.25, deepest_px * 0.5));
  return offsets;
}

// The offset loops of one mark, level by level (outermost first): CGAL's straight-skeleton offsets of
// its outlines, or the distance-transform level sets when CGAL fails on any outline.
std::vector<std::vector<Loop>> mark_levels(const cv::Mat& comp, const cv::Mat& dist, const std::vector<double>& offsets,
                                           double simplify_px, MarkFillStats& st) {
  std::vector<std::vector<Loop>> levels;
  std::vector<PolygonWithHoles> shapes;
  bool cgal_ok = outlines::component_outlines(comp, {simplify_px, 0.0}, shapes);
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
    levels = raster_offsets(dist, offsets, simplify_px);
  }
  return levels;
}

struct LoopVertex {
  std::size_t loop = 0, vertex = 0;
};

// The vertex of the first `outer` loops nearest to `at`, in ROI pixels.
LoopVertex nearest_outer_vertex(const std::vector<Loop>& loops, std::size_t outer, cv::Point2d at) {
  LoopVertex got;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t l = 0; l < outer; ++l)
    for (std::size_t v = 0; v < loops[l].size(); ++v)
      if (const double d = cv::norm(loops[l][v] - at); d < best) best = d, got = {l, v};
  return got;
}

// One mark's pen paths, outside in: each loop joins the path at its point nearest to where the path
// stands, while the join stays inside the mark (at least `join_depth` px from paper); otherwise a new
// path starts. The first path starts at `first` (the vertex nearest the entry, or loop 0's start);
// path_entry gets `entry` for that path and -1 for the others.
std::vector<std::vector<cv::Point2d>> chain_loops(const std::vector<Loop>& loops, const cv::Mat& dist,
                                                  double join_depth, LoopVertex first, int entry,
                                                  std::vector<int>& path_entry) {
  std::vector<bool> used(loops.size(), false);
  std::vector<std::vector<cv::Point2d>> paths;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const std::size_t head = k == 0 ? first.loop : k == first.loop ? 0 : k;
    if (used[head]) continue;
    used[head] = true;
    const std::size_t start = k == 0 ? first.vertex : 0;
    std::vector<cv::Point2d> path;
    for (std::size_t j = 0; j <= loops[head].size(); ++j) path.push_back(loops[head][(start + j) % loops[head].size()]);
    path_entry.push_back(k == 0 ? entry : -1);
    for (;;) {
      const cv::Point2d at = path.back();
      double best = std::numeric_limits<double>::infinity();
      LoopVertex next;
      for (std::size_t l = 0; l < loops.size(); ++l) {
        if (used[l]) continue;
        for (std::size_t v = 0; v < loops[l].size(); ++v)
          if (const double d = cv::norm(loops[l][v] - at); d < best) best = d, next = {l, v};
      }
      if (!std::isfinite(best) || !join_inside(dist, at, loops[next.loop][next.vertex], join_depth)) break;
      used[next.loop] = true;
      const Loop& l = loops[next.loop];
      for (std::size_t step = 0; step <= l.size(); ++step) path.push_back(l[(next.vertex + step) % l.size()]);
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

}  // namespace

std::vector<Stroke> fill_marks(const cv::Mat& marks, const SketchRaster& frame, const MarkFillOptions& o,
                               MarkFillStats* stats, const std::vector<Vec2>& entries_mm,
                               std::vector<int>* entry_of_path) {
  CV_Assert(marks.type() == CV_8UC1);
  MarkFillStats st;
  std::vector<Stroke> out;
  const double brush_px = o.pen_width_mm / frame.mm_per_px, radius = 0.5 * brush_px,
               pitch = std::max(0.5, o.pitch_brushes * brush_px);
  cv::Mat labels, cc_stats, centroids;
  const int n = cv::connectedComponentsWithStats(marks, labels, cc_stats, centroids, 8, CV_32S);
  const std::vector<int> entry_mark = marks_of_entries(labels, frame, entries_mm, o.entry_reach_px);
  for (int i = 1; i < n; ++i) {
    ++st.marks;
    const cv::Rect box(cc_stats.at<int>(i, cv::CC_STAT_LEFT), cc_stats.at<int>(i, cv::CC_STAT_TOP),
                       cc_stats.at<int>(i, cv::CC_STAT_WIDTH), cc_stats.at<int>(i, cv::CC_STAT_HEIGHT));
    const cv::Rect roi = (box + cv::Size(4, 4) - cv::Point(2, 2)) & cv::Rect(0, 0, marks.cols, marks.rows);
    const cv::Mat comp = labels(roi) == i;
    cv::Mat dist;
    cv::distanceTransform(comp, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    double deepest = 0;
    cv::minMaxLoc(dist, nullptr, &deepest);
    const std::vector<std::vector<Loop>> levels =
        mark_levels(comp, dist, loop_offsets(radius, pitch, deepest), o.simplify_px, st);
    const std::size_t outer = levels.empty() ? 0 : levels.front().size();
    std::vector<Loop> loops;
    for (const auto& level : levels) loops.insert(loops.end(), level.begin(), level.end());
    st.loops += int(loops.size());

    int entry = -1;
    for (std::size_t e = 0; e < entries_mm.size() && entry < 0; ++e)
      if (entry_mark[e] == i) entry = int(e);
    LoopVertex first;
    if (entry >= 0 && !loops.empty()) {
      const Vec2 px = frame.mm_to_px(entries_mm[std::size_t(entry)]);
      first = nearest_outer_vertex(loops, outer, cv::Point2d(px.x() - roi.x, px.y() - roi.y));
    }
    std::vector<int> path_entry;
    const auto paths = chain_loops(loops, dist, std::max(0.5, radius - 1.0), first, entry, path_entry);
    for (std::size_t p = 0; p < paths.size(); ++p) {
      if (entry_of_path) entry_of_path->push_back(path_entry[p]);
      Stroke s;
      s.kind = StrokeKind::Fill;
      for (const cv::Point2d& q : paths[p]) s.points.push_back(frame.px_to_mm(Vec2(q.x + roi.x, q.y + roi.y)));
      out.push_back(std::move(s));
      ++st.paths;
    }
  }
  if (stats) *stats = st;
  return out;
}

}  // namespace aisketch
