#include "planning/double_line_merge.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "planning/polyline_frames.hpp"

namespace aisketch {

namespace {

// Samples of every live line in cells of max_apart; an entry is stale once its stroke changed.
class SampleGrid {
 public:
  explicit SampleGrid(double cell) : cell_(cell) {}
  struct Entry {
    std::size_t stroke, sample;
    int version;
  };
  void add(std::size_t stroke, int version, const std::vector<PolylineSample>& samples) {
    for (std::size_t k = 0; k < samples.size(); ++k) cells_[key(samples[k].p)].push_back({stroke, k, version});
  }
  template <typename F>
  void near(const Vec2& p, F&& visit) const {
    const long cx = long(std::floor(p.x() / cell_)), cy = long(std::floor(p.y() / cell_));
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(pack(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Entry& e : it->second) visit(e);
      }
  }

 private:
  static long long pack(long x, long y) {
    return (static_cast<long long>(x) << 32) ^ static_cast<long long>(static_cast<unsigned int>(y));
  }
  long long key(const Vec2& p) const { return pack(long(std::floor(p.x() / cell_)), long(std::floor(p.y() / cell_))); }
  double cell_;
  std::unordered_map<long long, std::vector<Entry>> cells_;
};

struct Partner {
  long stroke = -1;
  std::size_t sample = 0;
};

}  // namespace

DoubleLineStats merge_double_lines(std::vector<Stroke>& strokes, double pen_mm, const DoubleLineOptions& o,
                                   const std::vector<char>& keep) {
  DoubleLineStats st;
  const double apart = o.max_apart_brushes * pen_mm;
  if (apart <= 0 || strokes.size() < 2 || o.step_mm <= 0) return st;
  const double min_cos = std::cos(o.max_angle_deg * M_PI / 180.0);

  // Moved lines stay within the strokes' bounding box (the paper holds it; smoothed offsets near an
  // edge could otherwise push a point a fraction of a millimetre past it).
  Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
  for (const Stroke& s : strokes)
    for (const Vec2& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  std::vector<std::vector<PolylineSample>> samples(strokes.size());
  std::vector<char> live(strokes.size(), 0), removed(strokes.size(), 0);
  std::vector<int> version(strokes.size(), 0);
  std::vector<std::vector<char>> moved(strokes.size());  // per sample: already on a centre line (moves once, never cut)
  SampleGrid grid(apart);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& s = strokes[i];
    if (s.kind != StrokeKind::Line || s.points.size() < 2 || s.length() < 1e-6 || (i < keep.size() && keep[i]))
      continue;
    samples[i] = resample_polyline(s.points, s.closed, o.step_mm);
    moved[i].assign(samples[i].size(), 0);
    live[i] = 1;
    grid.add(i, 0, samples[i]);
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return strokes[a].length() < strokes[b].length(); });

  auto nearest_parallel = [&](const PolylineSample& q, std::size_t self, long only) {
    Partner best;
    double best_d = apart;
    grid.near(q.p, [&](const SampleGrid::Entry& e) {
      if (e.stroke == self || !live[e.stroke] || e.version != version[e.stroke]) return;
      if ((only >= 0 && e.stroke != std::size_t(only)) || moved[e.stroke][e.sample]) return;
      const PolylineSample& c = samples[e.stroke][e.sample];
      const double d = (c.p - q.p).norm();
      if (d > best_d || std::abs(c.tangent.dot(q.tangent)) < min_cos) return;
      best_d = d;
      best = {long(e.stroke), e.sample};
    });
    return best;
  };

  std::vector<Stroke> pieces;  // leftovers, appended at the end
  for (const std::size_t a : order) {
    if (!live[a]) continue;
    const std::vector<PolylineSample>& sa = samples[a];
    const std::size_t n = sa.size();
    if (n < 2) continue;
    std::vector<Partner> partner(n);
    std::unordered_map<long, int> votes;
    for (std::size_t i = 0; i < n; ++i) {
      if (moved[a][i]) continue;
      partner[i] = nearest_parallel(sa[i], a, -1);
      if (partner[i].stroke >= 0) ++votes[partner[i].stroke];
    }
    if (votes.empty()) continue;
    long b = -1;
    int most = 0;
    for (const auto& [s, v] : votes)
      if (v > most || (v == most && s < b)) b = s, most = v;
    // Samples doubled by b: those whose nearest parallel neighbour on b is within reach (not only
    // those b is nearest for, so a third line in between does not cut the stretch).
    std::vector<char> doubled(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      doubled[i] = !moved[a][i] && (partner[i].stroke == b || nearest_parallel(sa[i], a, b).stroke == b);
    for (std::size_t i = 1; i + 1 < n; ++i)  // one- and two-sample holes close
      if (!doubled[i] && !moved[a][i] && doubled[i - 1] && (doubled[i + 1] || (i + 2 < n && doubled[i + 2])))
        doubled[i] = 1;

    // The stretches to merge.
    std::vector<char> cut(n, 0);
    const Stroke& A = strokes[a];
    if (A.closed) {
      const auto count = std::count(doubled.begin(), doubled.end(), char(1));
      if (double(count) >= 0.9 * double(n)) std::fill(cut.begin(), cut.end(), char(1));
    } else {
      for (std::size_t i = 0; i < n;) {
        if (!doubled[i]) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while (j + 1 < n && doubled[j + 1]) ++j;
        const double len = sa[j].s - sa[i].s;
        const bool at_end = i == 0 || j == n - 1;
        if (len >= (at_end ? o.min_end_run_mm : o.min_inner_run_mm))
          std::fill(cut.begin() + long(i), cut.begin() + long(j) + 1, char(1));
        i = j + 1;
      }
    }
    if (std::find(cut.begin(), cut.end(), char(1)) == cut.end()) continue;

    // b moves halfway toward the cut stretch, sideways (along its normal), tapered by smoothing the
    // offsets along it; samples already moved stay.
    const std::size_t bs = std::size_t(b);
    const std::vector<PolylineSample>& sb = samples[bs];
    std::vector<Vec2> offset(sb.size(), Vec2::Zero());
    std::vector<PolylineSample> cut_samples;
    for (std::size_t i = 0; i < n; ++i)
      if (cut[i]) cut_samples.push_back(sa[i]);
    for (std::size_t j = 0; j < sb.size(); ++j) {
      if (moved[bs][j]) continue;
      double best = apart;
      const Vec2 normal(-sb[j].tangent.y(), sb[j].tangent.x());
      for (const PolylineSample& c : cut_samples) {
        const double d = (c.p - sb[j].p).norm();
        if (d <= best && std::abs(c.tangent.dot(sb[j].tangent)) >= min_cos)
          best = d, offset[j] = 0.5 * (c.p - sb[j].p).dot(normal) * normal;
      }
    }
    const int taper = std::max(1, int(std::lround(pen_mm / o.step_mm)));
    for (int pass = 0; pass < taper; ++pass) {
      std::vector<Vec2> next = offset;
      for (std::size_t j = 0; j < offset.size(); ++j) {
        const Vec2& l = offset[j > 0 ? j - 1 : (strokes[bs].closed ? offset.size() - 1 : j)];
        const Vec2& r = offset[j + 1 < offset.size() ? j + 1 : (strokes[bs].closed ? 0 : j)];
        next[j] = moved[bs][j] ? offset[j] : Vec2(0.25 * l + 0.5 * offset[j] + 0.25 * r);
      }
      offset = std::move(next);
    }
    std::vector<Vec2> shifted;
    shifted.reserve(sb.size());
    for (std::size_t j = 0; j < sb.size(); ++j) shifted.push_back((sb[j].p + offset[j]).cwiseMax(lo).cwiseMin(hi));
    strokes[bs].points = simplify_polyline(shifted, strokes[bs].closed, o.simplify_mm);
    // The moved samples, carried to the new sampling by arc-length fraction.
    std::vector<char> was_moved(sb.size());
    for (std::size_t j = 0; j < sb.size(); ++j) was_moved[j] = moved[bs][j] || offset[j].norm() > 1e-3;
    const std::size_t old_n = sb.size();  // sb is samples[bs]: replaced next
    samples[bs] = resample_polyline(strokes[bs].points, strokes[bs].closed, o.step_mm);
    const double new_total = samples[bs].back().s;
    moved[bs].assign(samples[bs].size(), 0);
    for (std::size_t k = 0; k < samples[bs].size(); ++k) {
      const double f = new_total > 0 ? samples[bs][k].s / new_total : 0.0;
      const auto j = std::size_t(std::lround(f * double(old_n - 1)));
      moved[bs][k] = was_moved[std::min(j, old_n - 1)];
    }
    grid.add(bs, ++version[bs], samples[bs]);

    // a gives way to what is left of it.
    ++st.merges;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (cut[i] && cut[i + 1]) st.merged_mm += sa[i + 1].s - sa[i].s;
    live[a] = 0;
    removed[a] = 1;
    bool any_piece = false;
    for (std::size_t i = 0; i < n;) {
      if (cut[i]) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < n && !cut[j + 1]) ++j;
      Stroke piece;
      piece.kind = StrokeKind::Line;
      for (std::size_t k = i; k <= j; ++k) piece.points.push_back(sa[k].p);
      piece.points = simplify_polyline(piece.points, false, o.simplify_mm);
      if (piece.points.size() >= 2 && sa[j].s - sa[i].s >= o.min_piece_mm) {
        pieces.push_back(std::move(piece));
        any_piece = true;
      } else {
        ++st.pieces_dropped;
      }
      i = j + 1;
    }
    if (!any_piece) ++st.strokes_removed;
  }
  if (st.merges == 0) return st;
  std::vector<Stroke> out;
  out.reserve(strokes.size() + pieces.size());
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (!removed[i]) out.push_back(std::move(strokes[i]));
  for (Stroke& p : pieces) out.push_back(std::move(p));
  strokes = std::move(out);
  return st;
}

}  // namespace aisketch
