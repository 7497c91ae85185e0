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

// Which of a's samples to merge: doubled stretches at least min_end_run_mm long at an end of a, or
// min_inner_run_mm inside it; a closed line all or nothing (at least 90 % doubled).
std::vector<char> stretches_to_merge(const std::vector<char>& doubled, const std::vector<PolylineSample>& sa,
                                     bool closed, const DoubleLineOptions& o) {
  const std::size_t n = sa.size();
  std::vector<char> cut(n, 0);
  if (closed) {
    const auto count = std::count(doubled.begin(), doubled.end(), char(1));
    if (double(count) >= 0.9 * double(n)) std::fill(cut.begin(), cut.end(), char(1));
    return cut;
  }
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
  return cut;
}

// How far each of b's samples moves: halfway toward the nearest parallel cut sample of a, sideways
// (along b's normal), tapered by smoothing the offsets along b over a pen width; samples already
// moved stay.
std::vector<Vec2> centre_offsets(const std::vector<PolylineSample>& sa, const std::vector<char>& cut,
                                 const std::vector<PolylineSample>& sb, const std::vector<char>& moved_b, bool b_closed,
                                 double apart, double min_cos, double pen_mm, double step_mm) {
  const std::size_t n = sa.size();
  std::vector<Vec2> offset(sb.size(), Vec2::Zero());
  std::vector<PolylineSample> cut_samples;
  for (std::size_t i = 0; i < n; ++i)
    if (cut[i]) cut_samples.push_back(sa[i]);
  for (std::size_t j = 0; j < sb.size(); ++j) {
    if (moved_b[j]) continue;
    double best = apart;
    const Vec2 normal(-sb[j].tangent.y(), sb[j].tangent.x());
    for (const PolylineSample& c : cut_samples) {
      const double d = (c.p - sb[j].p).norm();
      if (d <= best && std::abs(c.tangent.dot(sb[j].tangent)) >= min_cos)
        best = d, offset[j] = 0.5 * (c.p - sb[j].p).dot(normal) * normal;
    }
  }
  const int taper = std::max(1, int(std::lround(pen_mm / step_mm)));
  for (int pass = 0; pass < taper; ++pass) {
    std::vector<Vec2> next = offset;
    for (std::size_t j = 0; j < offset.size(); ++j) {
      const Vec2& l = offset[j > 0 ? j - 1 : (b_closed ? offset.size() - 1 : j)];
      const Vec2& r = offset[j + 1 < offset.size() ? j + 1 : (b_closed ? 0 : j)];
      next[j] = moved_b[j] ? offset[j] : Vec2(0.25 * l + 0.5 * offset[j] + 0.25 * r);
    }
    offset = std::move(next);
  }
  return offset;
}

// What is left of a once its cut stretches are merged: each uncut run at least min_piece_mm long, as
// a new line stroke appended to pieces (shorter ones dropped and counted). Whether any piece is left.
bool leftover_pieces(const std::vector<PolylineSample>& sa, const std::vector<char>& cut, const DoubleLineOptions& o,
                     std::vector<Stroke>& pieces, int* dropped) {
  const std::size_t n = sa.size();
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
      ++*dropped;
    }
    i = j + 1;
  }
  return any_piece;
}

// b moved onto the centre line between it and a's cut stretches (centre_offsets), kept within the
// strokes' bounding box [lo, hi], simplified, and resampled, its samples' "moved" marks carried to the
// new sampling by arc-length fraction.
void move_onto_centre_line(Stroke& b_stroke, std::vector<PolylineSample>& b_samples, std::vector<char>& b_moved,
                           const std::vector<PolylineSample>& sa, const std::vector<char>& cut, const Vec2& lo,
                           const Vec2& hi, double apart, double min_cos, double pen_mm, const DoubleLineOptions& o) {
  const std::vector<PolylineSample>& sb = b_samples;  // replaced below: old_n keeps its size
  const std::vector<Vec2> offset =
      centre_offsets(sa, cut, sb, b_moved, b_stroke.closed, apart, min_cos, pen_mm, o.step_mm);
  std::vector<Vec2> shifted;
  shifted.reserve(sb.size());
  for (std::size_t j = 0; j < sb.size(); ++j) shifted.push_back((sb[j].p + offset[j]).cwiseMax(lo).cwiseMin(hi));
  b_stroke.points = simplify_polyline(shifted, b_stroke.closed, o.simplify_mm);
  // The moved samples, carried to the new sampling by arc-length fraction.
  std::vector<char> was_moved(sb.size());
  for (std::size_t j = 0; j < sb.size(); ++j) was_moved[j] = b_moved[j] || offset[j].norm() > 1e-3;
  const std::size_t old_n = sb.size();  // sb is b_samples: replaced next
  b_samples = resample_polyline(b_stroke.points, b_stroke.closed, o.step_mm);
  const double new_total = b_samples.back().s;
  b_moved.assign(b_samples.size(), 0);
  for (std::size_t k = 0; k < b_samples.size(); ++k) {
    const double f = new_total > 0 ? b_samples[k].s / new_total : 0.0;
    const auto j = std::size_t(std::lround(f * double(old_n - 1)));
    b_moved[k] = was_moved[std::min(j, old_n - 1)];
  }
}

// The strokes not removed, then the leftover pieces.
std::vector<Stroke> surviving_strokes(std::vector<Stroke>& strokes, const std::vector<char>& removed,
                                      std::vector<Stroke>& pieces) {
  std::vector<Stroke> out;
  out.reserve(strokes.size() + pieces.size());
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (!removed[i]) out.push_back(std::move(strokes[i]));
  for (Stroke& p : pieces) out.push_back(std::move(p));
  return out;
}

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
    const std::vector<char> cut = stretches_to_merge(doubled, sa, strokes[a].closed, o);
    if (std::find(cut.begin(), cut.end(), char(1)) == cut.end()) continue;

    // b moves halfway toward the cut stretch, sideways (along its normal), tapered by smoothing the
    // offsets along it; samples already moved stay.
    const std::size_t bs = std::size_t(b);
    move_onto_centre_line(strokes[bs], samples[bs], moved[bs], sa, cut, lo, hi, apart, min_cos, pen_mm, o);
    grid.add(bs, ++version[bs], samples[bs]);

    // a gives way to what is left of it.
    ++st.merges;
    for (std::size_t i = 0; i + 1 < n; ++i)
      if (cut[i] && cut[i + 1]) st.merged_mm += sa[i + 1].s - sa[i].s;
    live[a] = 0;
    removed[a] = 1;
    const bool any_piece = leftover_pieces(sa, cut, o, pieces, &st.pieces_dropped);
    if (!any_piece) ++st.strokes_removed;
  }
  if (st.merges > 0) strokes = surviving_strokes(strokes, removed, pieces);
  return st;
}

}  // namespace aisketch
