#include "planning/gap_bridging.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "planning/disjoint_sets.hpp"
#include "planning/polyline_frames.hpp"

namespace aisketch {

namespace {

struct End {
  std::size_t stroke;
  bool back;    // the stroke's last point (else its first)
  Vec2 p, out;  // position; unit direction leaving the line there (zero for a dot)
};

struct Bridge {
  std::size_t a, b;  // ends
  double gap, cost;
};

double angle_deg(const Vec2& u, const Vec2& v) { return std::acos(std::clamp(u.dot(v), -1.0, 1.0)) * 180.0 / M_PI; }

// Every pair of ends of different strokes within max_gap whose bridge turns each line by at most
// max_turn_deg (any turn within snap), from a grid of gap-sized cells.
std::vector<Bridge> candidate_bridges(const std::vector<End>& ends, double max_gap, double snap,
                                      const GapBridgeOptions& o) {
  std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
  auto cell_of = [&](const Vec2& p) {
    return std::pair<long, long>(long(std::floor(p.x() / max_gap)), long(std::floor(p.y() / max_gap)));
  };
  for (std::size_t e = 0; e < ends.size(); ++e) cells[cell_of(ends[e].p)].push_back(e);
  std::vector<Bridge> bridges;
  for (std::size_t e = 0; e < ends.size(); ++e) {
    const auto [cx, cy] = cell_of(ends[e].p);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (const std::size_t f : it->second) {
          if (f <= e || ends[f].stroke == ends[e].stroke) continue;
          const End &a = ends[e], &b = ends[f];
          const Vec2 d = b.p - a.p;
          const double gap = d.norm();
          if (gap > max_gap) continue;
          double turn = 0.0;
          if (gap > snap) {
            if (a.out.isZero() || b.out.isZero()) continue;
            const Vec2 u = d / gap;
            turn = std::max(angle_deg(a.out, u), angle_deg(u, -b.out));
            if (turn > o.max_turn_deg) continue;
          }
          // Straighter bridges first at equal length: a turn of max_turn counts as another gap.
          bridges.push_back({e, f, gap, gap * (1.0 + turn / std::max(1e-9, o.max_turn_deg))});
        }
      }
  }
  return bridges;
}

}  // namespace

GapBridgeStats bridge_gaps(std::vector<Stroke>& strokes, double pen_mm, const GapBridgeOptions& o) {
  GapBridgeStats st;
  const double max_gap = o.max_gap_brushes * pen_mm, snap = o.snap_brushes * pen_mm;
  if (max_gap <= 0 || strokes.size() < 2) return st;

  std::vector<End> ends;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    if (s.kind != StrokeKind::Line || s.closed || s.points.empty()) continue;
    ends.push_back({i, false, s.points.front(), end_direction(s.points, false, o.tangent_mm)});
    ends.push_back({i, true, s.points.back(), end_direction(s.points, true, o.tangent_mm)});
  }

  std::vector<Bridge> bridges = candidate_bridges(ends, max_gap, snap, o);
  st.candidates = int(bridges.size());
  if (bridges.empty()) return st;
  std::sort(bridges.begin(), bridges.end(), [](const Bridge& x, const Bridge& y) { return x.cost < y.cost; });

  // Greedy matching of ends; chains of strokes stay paths (no bridge within one chain).
  std::vector<char> used(ends.size(), 0);
  DisjointSets chain(strokes.size());
  std::vector<long> link(ends.size(), -1);  // end → the end it is bridged to
  for (const Bridge& b : bridges) {
    if (used[b.a] || used[b.b]) continue;
    if (chain.find(ends[b.a].stroke) == chain.find(ends[b.b].stroke)) continue;
    used[b.a] = used[b.b] = 1;
    link[b.a] = long(b.b);
    link[b.b] = long(b.a);
    chain.join(ends[b.a].stroke, ends[b.b].stroke);
    ++st.bridges;
    st.bridged_mm += b.gap;
  }
  if (st.bridges == 0) return st;

  // Each stroke's two end indices, to walk the chains.
  std::vector<long> front_end(strokes.size(), -1), back_end(strokes.size(), -1);
  for (std::size_t e = 0; e < ends.size(); ++e) (ends[e].back ? back_end : front_end)[ends[e].stroke] = long(e);
  std::vector<char> done(strokes.size(), 0);
  std::vector<Stroke> out;
  out.reserve(strokes.size() - std::size_t(st.bridges));
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if (done[i]) continue;
    if (front_end[i] < 0) {  // not bridgeable: kept as it is
      out.push_back(std::move(strokes[i]));
      done[i] = 1;
      continue;
    }
    // Walk to one end of i's chain, then along it.
    std::size_t s = i;
    bool entered_at_front = true;  // the end of s through which the walk enters it
    {
      long e = front_end[s];
      while (link[std::size_t(e)] >= 0) {
        const End& next = ends[std::size_t(link[std::size_t(e)])];
        s = next.stroke;
        e = next.back ? front_end[s] : back_end[s];  // leave s through its other end
        if (s == i) break;                           // cannot happen: chains are paths
      }
      // s is the chain's first stroke; e is its free end.
      entered_at_front = !ends[std::size_t(e)].back;
    }
    Stroke joined;
    joined.kind = StrokeKind::Line;
    for (;;) {
      done[s] = 1;
      std::vector<Vec2>& pts = strokes[s].points;
      if (!entered_at_front) std::reverse(pts.begin(), pts.end());
      const bool same_point = !joined.points.empty() && (joined.points.back() - pts.front()).norm() < 1e-9;
      joined.points.insert(joined.points.end(), pts.begin() + (same_point ? 1 : 0), pts.end());
      const long leave = entered_at_front ? back_end[s] : front_end[s];
      const long to = link[std::size_t(leave)];
      if (to < 0) break;
      s = ends[std::size_t(to)].stroke;
      entered_at_front = !ends[std::size_t(to)].back;
    }
    out.push_back(std::move(joined));
  }
  strokes = std::move(out);
  return st;
}

}  // namespace aisketch
