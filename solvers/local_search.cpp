#include "solvers/local_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <random>

#include "solvers/point_index.hpp"

namespace aisketch {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kEps = 1e-10;

class Improver {
 public:
  Improver(Tour& tour, const MoveCost& cost, const LocalSearchOptions& o)
      : t_(tour),
        c_(cost),
        o_(o),
        n_(long(tour.size())),
        pos_(tour.size()),
        queued_(tour.size(), 0),
        rng_(o.seed),
        deadline_(Clock::now() + std::chrono::microseconds(long(o.time_limit_ms * 1000.0))) {
    reindex(0, n_ - 1);
    build_candidates();
  }

  LocalSearchStats run() {
    LocalSearchStats s;
    s.start_cost = cost_ = t_.total(c_);
    // 2-opt alone first: it is cheap and gets most of the gain, then Or-opt joins in.
    or_opt_ = false;
    for (long i = 0; i < n_; ++i) push(i);
    descend();
    if (o_.or_opt) {
      or_opt_ = true;
      for (long i = 0; i < n_; ++i) push(i);
      descend();
    }
    if (o_.lk_depth > 0) {
      lk_ = true;
      for (long i = 0; i < n_; ++i) push(i);
      descend();
    }
    double best = cost_;
    if (o_.kicks && n_ >= 8) {
      // The best tour so far; a kick that does not beat it is undone by copying back only the
      // positions the kick and its descent touched.
      best_steps_ = t_.steps();
      const long stall = o_.stall_kicks_per_stroke > 0
                             ? std::max(kMinStallKicks, long(std::ceil(o_.stall_kicks_per_stroke * double(n_))))
                             : -1;
      while (!out_of_time() && (o_.max_kicks < 0 || s.kicks < o_.max_kicks)) {
        if (stall > 0 && s.kicks - s.last_improving_kick >= stall) {
          s.stalled = true;
          break;
        }
        dirty_lo_ = n_;
        dirty_hi_ = -1;
        kick();
        descend();
        ++s.kicks;
        if (dirty_hi_ < dirty_lo_) continue;  // nothing moved
        auto& st = t_.mutable_steps();
        const auto lo = st.begin() + dirty_lo_, hi = st.begin() + dirty_hi_ + 1;
        if (cost_ < best - kEps) {
          best = cost_;
          ++s.kicks_accepted;
          s.last_improving_kick = s.kicks;
          std::copy(lo, hi, best_steps_.begin() + dirty_lo_);
        } else {
          std::copy(best_steps_.begin() + dirty_lo_, best_steps_.begin() + dirty_hi_ + 1, lo);
          reindex(dirty_lo_, dirty_hi_);
          cost_ = best;
        }
      }
    }
    s.moves = moves_;
    s.hit_time_limit = out_of_time();
    s.end_cost = t_.total(c_);
    return s;
  }

 private:
  // ---- bookkeeping -------------------------------------------------------------------------------
  bool out_of_time() {
    if (++clock_checks_ % 64 != 0) return timed_out_;
    const auto now = Clock::now();
    timed_out_ = now >= deadline_;
    if (o_.progress && now >= next_report_) {
      next_report_ = now + std::chrono::milliseconds(100);
      const double spent_ms = o_.time_limit_ms - std::chrono::duration<double, std::milli>(deadline_ - now).count();
      o_.progress(std::size_t(std::clamp(spent_ms, 0.0, o_.time_limit_ms)), std::size_t(o_.time_limit_ms));
    }
    return timed_out_;
  }
  void reindex(long a, long b) {
    touch(a, b);
    for (long k = std::max(0L, a); k <= std::min(b, n_ - 1); ++k) pos_[t_.steps()[std::size_t(k)].stroke] = k;
  }
  // Widens the range of positions changed since the last kick began.
  void touch(long a, long b) {
    dirty_lo_ = std::min(dirty_lo_, std::max(0L, a));
    dirty_hi_ = std::max(dirty_hi_, std::min(b, n_ - 1));
  }
  void push(long k) {
    if (k < 0 || k >= n_) return;
    const std::size_t s = t_.steps()[std::size_t(k)].stroke;
    if (!queued_[s]) {
      queued_[s] = 1;
      queue_.push_back(s);
    }
  }
  double e(long k) const { return t_.edge(k, c_); }
  bool closed(long k) const { return t_.strokes()[t_.steps()[std::size_t(k)].stroke].closed; }

  // Candidate lists: for each stroke, the strokes whose ends (or loop anchors) lie nearest its ends.
  void build_candidates() {
    std::vector<Vec2> pts;
    std::vector<std::size_t> owner;
    for (long k = 0; k < n_; ++k) {
      const auto& step = t_.steps()[std::size_t(k)];
      const Stroke& s = t_.strokes()[step.stroke];
      pts.push_back(t_.entry(k));
      owner.push_back(step.stroke);
      if (!s.closed) {
        pts.push_back(t_.exit(k));
        owner.push_back(step.stroke);
      }
    }
    PointIndex index(pts);
    cand_.assign(t_.strokes().size(), {});
    for (std::size_t p = 0; p < pts.size(); ++p) {
      for (int q : index.k_nearest(pts[p], o_.neighbours + 2)) {
        const std::size_t other = owner[std::size_t(q)];
        if (other == owner[p]) continue;
        auto& list = cand_[owner[p]];
        if (std::find(list.begin(), list.end(), other) == list.end()) list.push_back(other);
      }
    }
  }

  // ---- moves -------------------------------------------------------------------------------------
  // Reverses positions a..b (flipping each stroke), replacing edges a−1 and b.
  void reverse_range(long a, long b) {
    auto& st = t_.mutable_steps();
    std::reverse(st.begin() + a, st.begin() + b + 1);
    for (long k = a; k <= b; ++k) st[std::size_t(k)].reversed = !st[std::size_t(k)].reversed;
    reindex(a, b);
    push(a - 1);
    push(a);
    push(b);
    push(b + 1);
    ++moves_;
  }

  // 2-opt on edges i < j: exit_i → exit_j and entry_{i+1} → entry_{j+1}.
  bool try_two_opt(long i, long j) {
    if (i > j) std::swap(i, j);
    if (i == j || i < -1 || j >= n_) return false;
    const double delta = c_(t_.exit(i), t_.exit(j)) + c_(t_.entry(i + 1), t_.entry(j + 1)) - e(i) - e(j);
    if (delta < -kEps) {
      cost_ += delta;
      reverse_range(i + 1, j);
      return true;
    }
    return false;
  }

  // Moves segment i..i+L−1 between positions j and j+1 (j outside the segment), optionally reversed.
  bool try_or_opt(long i, long L, long j) {
    const long last = i + L - 1;
    if (i < 0 || last >= n_ || (j >= i - 1 && j <= last)) return false;
    const double removed = c_(t_.exit(i - 1), t_.entry(last + 1)) - e(i - 1) - e(last);
    const double keep = c_(t_.exit(j), t_.entry(i)) + c_(t_.exit(last), t_.entry(j + 1)) - e(j);
    const double flip = c_(t_.exit(j), t_.exit(last)) + c_(t_.entry(i), t_.entry(j + 1)) - e(j);
    const bool reversed = flip < keep;
    const double delta = removed + std::min(keep, flip);
    if (delta >= -kEps) return false;
    cost_ += delta;
    auto& st = t_.mutable_steps();
    std::vector<PlanStep> seg(st.begin() + i, st.begin() + last + 1);
    if (reversed) {
      std::reverse(seg.begin(), seg.end());
      for (auto& s : seg) s.reversed = !s.reversed;
    }
    st.erase(st.begin() + i, st.begin() + last + 1);
    const long insert_at = j < i ? j + 1 : j + 1 - L;
    st.insert(st.begin() + insert_at, seg.begin(), seg.end());
    const long lo = std::min(i, insert_at), hi = std::max(last, insert_at + L - 1);
    reindex(lo, hi);
    push(i - 1);
    push(i);
    push(insert_at - 1);
    push(insert_at);
    push(insert_at + L - 1);
    push(insert_at + L);
    ++moves_;
    return true;
  }

  // A closed stroke starts (and ends) at whichever vertex makes its two moves cheapest.
  bool try_reanchor(long k) {
    const Stroke& s = t_.strokes()[t_.steps()[std::size_t(k)].stroke];
    if (!s.closed || s.points.size() < 2) return false;
    const Vec2 a = t_.exit(k - 1), b = t_.entry(k + 1);
    const double now = e(k - 1) + e(k);
    std::size_t best_v = t_.steps()[std::size_t(k)].start_vertex;
    double best = now;
    for (std::size_t v = 0; v < s.points.size(); ++v) {
      const double c = c_(a, s.points[v]) + c_(s.points[v], b);
      if (c < best - kEps) {
        best = c;
        best_v = v;
      }
    }
    if (best_v == t_.steps()[std::size_t(k)].start_vertex) return false;
    cost_ += best - now;
    t_.mutable_steps()[std::size_t(k)].start_vertex = best_v;
    touch(k, k);
    push(k - 1);
    push(k + 1);
    ++moves_;
    return true;
  }

  // ---- LK-style chain ----------------------------------------------------------------------------
  // A chain of 2-opt moves that keeps one end t1 of a removed edge fixed (Lin–Kernighan with 2-opt
  // sub-moves, as in Chained LK): remove t1–t2, add t2–t3 for a candidate t3 of t2 while the running
  // gain stays positive, remove t3's tour edge t3–t4 so that t1–t4 closes the tour, and go on from t4.
  // The chain stops at lk_depth steps; its best closed gain is taken, the steps after it dropped. A
  // chain whose every prefix loses changes nothing, so the move never makes the tour worse.
  //
  // The chain runs on a virtual tour: its reversals are kept as a list of position ranges and only an
  // improving prefix is applied to the array, so a chain costs O(depth²) per candidate, not O(n).
  // The state is the edge index `e` holding t1–t2 and which side t1 is on: t1 = exit(e) ("t1 exits")
  // or t1 = entry(e + 1).
  struct Reversal {
    long a, b;  // positions a..b reversed
  };

  // Where virtual position p lies in the array, and whether its stroke is drawn the other way round.
  std::pair<long, bool> v_base(long p) const {
    bool flipped = false;
    for (auto r = vrev_.rbegin(); r != vrev_.rend(); ++r) {
      if (p >= r->a && p <= r->b) {
        p = r->a + r->b - p;
        flipped = !flipped;
      }
    }
    return {p, flipped};
  }
  long v_pos(std::size_t stroke) const {
    long p = pos_[stroke];
    for (const Reversal& r : vrev_)
      if (p >= r.a && p <= r.b) p = r.a + r.b - p;
    return p;
  }
  Vec2 v_entry(long p) const {
    if (p < 0 || p >= n_) return t_.home();
    const auto [q, flipped] = v_base(p);
    return flipped ? t_.exit(q) : t_.entry(q);
  }
  Vec2 v_exit(long p) const {
    if (p < 0 || p >= n_) return t_.home();
    const auto [q, flipped] = v_base(p);
    return flipped ? t_.entry(q) : t_.exit(q);
  }
  std::size_t v_stroke(long p) const { return t_.steps()[std::size_t(v_base(p).first)].stroke; }

  // One step of a chain: the 2-opt on the chain's edge e and edge j, adding t2–t3 and removing t3–t4.
  struct LkStep {
    long j;
    double added, removed;
    Vec2 t4;
  };

  // The steps from state (e, t1_exits) whose running gain stays positive, best first by the classic
  // LK rule (largest d(t3,t4) − d(t2,t3)), at most `keep` of them.
  void lk_steps(long e, bool t1_exits, double g, std::size_t keep, std::vector<LkStep>& out) const {
    out.clear();
    const long t2_pos = t1_exits ? e + 1 : e;
    if (t2_pos < 0 || t2_pos >= n_) return;  // t2 is home: it has no candidate list
    const Vec2 t2 = t1_exits ? v_entry(e + 1) : v_exit(e);
    for (std::size_t other : cand_[v_stroke(t2_pos)]) {
      const long p = v_pos(other);
      long j;
      Vec2 t3, t4;
      if (t1_exits) {  // t2 = entry(e+1) joins t3 = entry(p); edge p−1, t4 = exit(p−1) → t3, goes
        j = p - 1;
        if (j == e) continue;
        t3 = v_entry(p);
        t4 = v_exit(j);
      } else {  // t2 = exit(e) joins t3 = exit(p); edge p, t3 → t4 = entry(p+1), goes
        j = p;
        if (j == e) continue;
        t3 = v_exit(p);
        t4 = v_entry(p + 1);
      }
      const double added = c_(t2, t3);
      if (g - added <= kEps) continue;
      out.push_back({j, added, c_(t3, t4), t4});
    }
    const auto better = [](const LkStep& x, const LkStep& y) { return x.removed - x.added > y.removed - y.added; };
    if (out.size() > keep) {
      std::partial_sort(out.begin(), out.begin() + long(keep), out.end(), better);
      out.resize(keep);
    } else {
      std::sort(out.begin(), out.end(), better);
    }
  }

  // Takes a step on the virtual tour: the 2-opt reverses the positions between edges e and j, after
  // which t1–t4 is edge e or edge j, with t1 on one side or the other.
  void lk_take(long& e, bool& t1_exits, long j) {
    vrev_.push_back({std::min(e, j) + 1, std::max(e, j)});
    if (t1_exits && j < e) {
      e = j;  // edge j: exit(j) = t4 → entry(j+1) = t1
      t1_exits = false;
    } else if (!t1_exits && j > e) {
      e = j;  // edge j: exit(j) = t1 → entry(j+1) = t4
      t1_exits = true;
    }  // otherwise edge e keeps t1 on its side, t4 on the other
  }

  // Tries the kLkBreadth best first steps from t1 = exit(e0) or entry(e0 + 1), each followed by the
  // best step at every later level, and applies the first chain with a positive closed gain (cut at
  // its best prefix).
  bool try_lk(long e0, bool t1_exits0) {
    constexpr std::size_t kLkBreadth = 3;
    const Vec2 t1 = t1_exits0 ? t_.exit(e0) : t_.entry(e0 + 1);
    // The open chain's gain, removed minus added, the closing edge not counted: at first the edge
    // t1–t2 itself; later each step's closing edge t1–t4 is what the next step takes away again.
    const double g0 = c_(t1, t1_exits0 ? t_.entry(e0 + 1) : t_.exit(e0));
    vrev_.clear();
    lk_steps(e0, t1_exits0, g0, kLkBreadth, lk_first_);
    for (const LkStep& first : lk_first_) {
      vrev_.clear();
      long e = e0;
      bool t1_exits = t1_exits0;
      double g = g0, best_gain = kEps;
      std::size_t best_len = 0;
      LkStep step = first;
      for (int depth = 0;; ++depth) {
        g += step.removed - step.added;
        const double closed_gain = g - c_(step.t4, t1);
        lk_take(e, t1_exits, step.j);
        if (closed_gain > best_gain) {
          best_gain = closed_gain;
          best_len = vrev_.size();
        }
        if (depth + 1 >= o_.lk_depth) break;
        lk_steps(e, t1_exits, g, 1, lk_next_);
        if (lk_next_.empty()) break;
        step = lk_next_.front();
      }
      if (best_len == 0) continue;
      const std::vector<Reversal> chain(vrev_.begin(), vrev_.begin() + long(best_len));
      vrev_.clear();
      for (const Reversal& r : chain) reverse_range(r.a, r.b);
      cost_ -= best_gain;
      return true;
    }
    vrev_.clear();
    return false;
  }

  // Candidates are tried only where the new edge is cheaper than an edge it replaces (the usual
  // neighbour-list gain test), which prunes most of them.
  bool improve_at(std::size_t stroke) {
    const long k = pos_[stroke];
    if (try_reanchor(k)) return true;
    if (try_two_opt(k - 1, k)) return true;  // flip in place
    const Vec2 in = t_.entry(k), out = t_.exit(k);
    const double e_in = e(k - 1), e_out = e(k);
    for (std::size_t other : cand_[stroke]) {
      const long m = pos_[other];
      const Vec2 m_in = t_.entry(m), m_out = t_.exit(m);
      // New edge exit_k → exit_m, or entry_k → entry_m.
      if (c_(out, m_out) < e_out && try_two_opt(k, m)) return true;
      if (c_(in, m_in) < e_in && try_two_opt(k - 1, m - 1)) return true;
      if (!or_opt_) continue;
      const bool near = std::min({c_(in, m_out), c_(in, m_in), c_(out, m_in), c_(out, m_out)}) < std::max(e_in, e_out);
      if (!near) continue;
      for (long L = 1; L <= 3; ++L) {
        // Put a segment of L strokes starting or ending at k right before or after the other stroke.
        if (try_or_opt(k, L, m) || try_or_opt(k, L, m - 1)) return true;
        if (try_or_opt(k - L + 1, L, m) || try_or_opt(k - L + 1, L, m - 1)) return true;
      }
    }
    if (lk_) {
      // t1 at either end of either of the stroke's two edges.
      if (try_lk(k, true) || try_lk(k, false) || try_lk(k - 1, true) || try_lk(k - 1, false)) return true;
    }
    return false;
  }

  void descend() {
    while (!queue_.empty()) {
      if (out_of_time()) break;
      const std::size_t s = queue_.front();
      queue_.pop_front();
      queued_[s] = 0;
      while (improve_at(s)) {
        if (out_of_time()) break;
      }
    }
    for (std::size_t s : queue_) queued_[s] = 0;
    queue_.clear();
  }

  // Double bridge inside a window: A B C D → A C B D, then the strokes around the cuts are revisited.
  void kick() {
    const long w = std::min<long>(n_, 12);
    const long start = std::uniform_int_distribution<long>(0, n_ - w)(rng_);
    std::vector<long> cut = {std::uniform_int_distribution<long>(1, w - 1)(rng_),
                             std::uniform_int_distribution<long>(1, w - 1)(rng_),
                             std::uniform_int_distribution<long>(1, w - 1)(rng_)};
    std::sort(cut.begin(), cut.end());
    if (cut[0] == cut[1] || cut[1] == cut[2]) return;
    auto window_cost = [&] {
      double sum = 0;
      for (long k = start - 1; k < start + w; ++k) sum += e(k);
      return sum;
    };
    const double before = window_cost();
    auto& st = t_.mutable_steps();
    const auto b = st.begin() + start;
    std::rotate(b + cut[0], b + cut[1], b + cut[2]);
    reindex(start, start + w - 1);
    cost_ += window_cost() - before;
    for (long k = start - 1; k <= start + w; ++k) push(k);
  }

  Tour& t_;
  const MoveCost& c_;
  LocalSearchOptions o_;
  long n_;
  std::vector<long> pos_;
  std::vector<std::vector<std::size_t>> cand_;
  std::deque<std::size_t> queue_;
  std::vector<char> queued_;
  std::mt19937 rng_;
  Clock::time_point deadline_, next_report_ = Clock::now();
  long moves_ = 0, clock_checks_ = 0;
  double cost_ = 0;  // the tour's total, kept up to date by every move
  bool or_opt_ = false;
  bool lk_ = false;
  std::vector<PlanStep> best_steps_;   // the best tour met by the kicks
  long dirty_lo_ = 0, dirty_hi_ = -1;  // positions changed since the current kick began
  std::vector<Reversal> vrev_;         // the LK chain's pending reversals, in order
  std::vector<LkStep> lk_first_, lk_next_;
  bool timed_out_ = false;
};

}  // namespace

LocalSearchStats improve_tour(Tour& tour, const MoveCost& cost, const LocalSearchOptions& options) {
  if (tour.size() < 2 || options.time_limit_ms <= 0) {
    LocalSearchStats s;
    s.start_cost = s.end_cost = tour.total(cost);
    return s;
  }
  return Improver(tour, cost, options).run();
}

}  // namespace aisketch
