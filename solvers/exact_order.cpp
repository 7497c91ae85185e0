#include "solvers/exact_order.hpp"

#include <limits>
#include <stdexcept>

namespace aisketch {

namespace {
struct Option {
  Vec2 entry, exit;
  PlanStep step;
};
}  // namespace

ExactOrder exact_order(const std::vector<Stroke>& strokes, const Vec2& home, const MoveCost& cost) {
  std::vector<std::size_t> ids;
  for (std::size_t i = 0; i < strokes.size(); ++i)
    if (!strokes[i].points.empty()) ids.push_back(i);
  const std::size_t n = ids.size();
  if (n > kExactOrderMaxStrokes)
    throw std::invalid_argument("exact ordering is limited to " + std::to_string(kExactOrderMaxStrokes) + " strokes");
  ExactOrder out;
  if (n == 0) {
    out.cost = cost(home, home);
    return out;
  }
  std::vector<std::vector<Option>> opts(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Stroke& s = strokes[ids[k]];
    if (s.closed) {
      for (std::size_t v = 0; v < s.points.size(); ++v)
        opts[k].push_back({s.points[v], s.points[v], {ids[k], false, v}});
    } else {
      opts[k].push_back({s.points.front(), s.points.back(), {ids[k], false, 0}});
      if (s.points.size() > 1) opts[k].push_back({s.points.back(), s.points.front(), {ids[k], true, 0}});
    }
  }
  // State (mask, stroke k, option o): cheapest way from home through `mask`, ending with k drawn as o.
  std::vector<std::size_t> base(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) base[k + 1] = base[k] + opts[k].size();
  const std::size_t states = base[n];
  const std::size_t masks = std::size_t(1) << n;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(masks * states, kInf);
  std::vector<int> from(masks * states, -1);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t o = 0; o < opts[k].size(); ++o)
      best[(std::size_t(1) << k) * states + base[k] + o] = cost(home, opts[k][o].entry);
  for (std::size_t mask = 1; mask < masks; ++mask)
    for (std::size_t k = 0; k < n; ++k) {
      if (!(mask >> k & 1)) continue;
      for (std::size_t o = 0; o < opts[k].size(); ++o) {
        const double here = best[mask * states + base[k] + o];
        if (here == kInf) continue;
        for (std::size_t m = 0; m < n; ++m) {
          if (mask >> m & 1) continue;
          const std::size_t next = mask | (std::size_t(1) << m);
          for (std::size_t p = 0; p < opts[m].size(); ++p) {
            const double c = here + cost(opts[k][o].exit, opts[m][p].entry);
            double& slot = best[next * states + base[m] + p];
            if (c < slot) {
              slot = c;
              from[next * states + base[m] + p] = int(base[k] + o);
            }
          }
        }
      }
    }
  const std::size_t full = masks - 1;
  double best_total = kInf;
  std::size_t best_state = 0;
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t o = 0; o < opts[k].size(); ++o) {
      const double c = best[full * states + base[k] + o] + cost(opts[k][o].exit, home);
      if (c < best_total) {
        best_total = c;
        best_state = base[k] + o;
      }
    }
  // Walk back.
  std::size_t mask = full, state = best_state;
  std::vector<PlanStep> rev;
  while (true) {
    std::size_t k = 0;
    while (base[k + 1] <= state) ++k;
    rev.push_back(opts[k][state - base[k]].step);
    const int prev = from[mask * states + state];
    mask &= ~(std::size_t(1) << k);
    if (prev < 0) break;
    state = std::size_t(prev);
  }
  out.steps.assign(rev.rbegin(), rev.rend());
  out.cost = best_total;
  return out;
}

}  // namespace aisketch
