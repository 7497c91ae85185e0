#include "planning/trail_joins.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "planning/disjoint_sets.hpp"
#include "planning/ink_coverage.hpp"

namespace aisketch {

namespace {

struct Candidate {
  int a, b;       // graph nodes
  double length;  // mm
};

// Better matching value: more joins, then less length.
struct Value {
  int joins = 0;
  double length = 0.0;
  bool better_than(const Value& o) const { return joins != o.joins ? joins > o.joins : length < o.length - 1e-12; }
};

// Exact: the best matching of a small cluster by dynamic programming over node subsets.
std::vector<int> match_exactly(int n, const std::vector<Candidate>& cands, const std::vector<int>& local) {
  std::vector<std::vector<std::pair<int, int>>> adj(static_cast<std::size_t>(n));  // (other local node, candidate)
  for (std::size_t c = 0; c < cands.size(); ++c) {
    const int a = local[std::size_t(cands[c].a)], b = local[std::size_t(cands[c].b)];
    if (a < 0 || b < 0) continue;
    adj[std::size_t(a)].emplace_back(b, int(c));
    adj[std::size_t(b)].emplace_back(a, int(c));
  }
  const std::size_t full = (std::size_t(1) << n) - 1;
  std::vector<Value> best(full + 1);
  std::vector<int> choice(full + 1, -1);  // candidate matching the lowest node, -1: it stays single
  for (std::size_t mask = 1; mask <= full; ++mask) {
    const int i = __builtin_ctzll(mask);
    const std::size_t rest = mask & ~(std::size_t(1) << i);
    best[mask] = best[rest];
    for (const auto& [j, c] : adj[std::size_t(i)]) {
      if (!(rest >> j & 1)) continue;
      Value v = best[rest & ~(std::size_t(1) << j)];
      ++v.joins;
      v.length += cands[std::size_t(c)].length;
      if (v.better_than(best[mask])) best[mask] = v, choice[mask] = c;
    }
  }
  std::vector<int> picked;
  for (std::size_t mask = full; mask;) {
    const int i = __builtin_ctzll(mask);
    const int c = choice[mask];
    mask &= ~(std::size_t(1) << i);
    if (c < 0) continue;
    picked.push_back(c);
    const int j = local[std::size_t(cands[std::size_t(c)].a)] == i ? local[std::size_t(cands[std::size_t(c)].b)]
                                                                   : local[std::size_t(cands[std::size_t(c)].a)];
    mask &= ~(std::size_t(1) << j);
  }
  return picked;
}

// Large clusters: shortest candidates first.
std::vector<int> match_greedily(const std::vector<Candidate>& cands, const std::vector<int>& in_cluster) {
  std::vector<int> order = in_cluster;
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return cands[std::size_t(x)].length < cands[std::size_t(y)].length; });
  std::map<int, bool> taken;
  std::vector<int> picked;
  for (const int c : order) {
    const auto& k = cands[std::size_t(c)];
    if (taken[k.a] || taken[k.b]) continue;
    taken[k.a] = taken[k.b] = true;
    picked.push_back(c);
  }
  return picked;
}

// The matching over the candidates not banned: clusters of the candidate graph matched on their own,
// exactly up to exact_nodes odd nodes, greedily beyond.
std::vector<int> match(const std::vector<Candidate>& cands, const std::vector<char>& banned,
                       const std::vector<int>& odd, std::size_t n, int exact_nodes) {
  DisjointSets cluster(n);
  for (std::size_t c = 0; c < cands.size(); ++c)
    if (!banned[c]) cluster.join(std::size_t(cands[c].a), std::size_t(cands[c].b));
  std::map<std::size_t, std::vector<int>> members, in_cluster;
  for (const int v : odd) members[cluster.find(std::size_t(v))].push_back(v);
  for (std::size_t c = 0; c < cands.size(); ++c)
    if (!banned[c]) in_cluster[cluster.find(std::size_t(cands[c].a))].push_back(int(c));
  std::vector<int> local(n, -1);
  std::vector<int> picked;
  for (const auto& [root, cs] : in_cluster) {
    const auto& nodes = members[root];
    if (int(nodes.size()) > std::min(exact_nodes, 20)) {  // the DP holds 2^n values
      const auto chosen = match_greedily(cands, cs);
      picked.insert(picked.end(), chosen.begin(), chosen.end());
      continue;
    }
    for (std::size_t k = 0; k < nodes.size(); ++k) local[std::size_t(nodes[k])] = int(k);
    std::vector<Candidate> sub;
    for (const int c : cs) sub.push_back(cands[std::size_t(c)]);
    for (const int c : match_exactly(int(nodes.size()), sub, local)) picked.push_back(cs[std::size_t(c)]);
    for (const int v : nodes) local[std::size_t(v)] = -1;
  }
  return picked;
}

}  // namespace

TrailJoinStats join_odd_nodes(StrokeGraph& g, const SketchRaster& sketch, const TrailJoinOptions& o) {
  TrailJoinStats st;
  if (o.reach_px <= 0 || g.nodes.empty() || sketch.ink.empty()) return st;
  const std::size_t n = g.nodes.size();
  std::vector<int> degree(n, 0);
  for (const auto& e : g.edges) ++degree[std::size_t(e.a)], ++degree[std::size_t(e.b)];
  std::vector<int> odd;
  for (std::size_t v = 0; v < n; ++v)
    if (degree[v] % 2) odd.push_back(int(v));

  // Candidates: odd pairs within reach (a grid of reach-sized cells), the join on the ink.
  const double reach_mm = o.reach_px * sketch.mm_per_px;
  std::map<std::pair<long, long>, std::vector<int>> cells;
  auto cell_of = [&](const Vec2& p) {
    return std::pair<long, long>(long(std::floor(p.x() / reach_mm)), long(std::floor(p.y() / reach_mm)));
  };
  for (const int v : odd) cells[cell_of(g.nodes[std::size_t(v)])].push_back(v);
  std::vector<Candidate> cands;
  for (const int v : odd) {
    const auto [cx, cy] = cell_of(g.nodes[std::size_t(v)]);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (const int w : it->second) {
          if (w <= v) continue;
          const double d = (g.nodes[std::size_t(v)] - g.nodes[std::size_t(w)]).norm();
          if (d > reach_mm || d < 1e-9) continue;
          if (off_ink_px(sketch, g.nodes[std::size_t(v)], g.nodes[std::size_t(w)]) > o.off_ink_px) continue;
          cands.push_back({v, w, d});
        }
      }
  }
  // A join between the only two odd nodes of a component would close it into a loop: no lift saved.
  DisjointSets comp(n);
  for (const auto& e : g.edges) comp.join(std::size_t(e.a), std::size_t(e.b));
  std::map<std::size_t, int> odd_in;
  for (const int v : odd) ++odd_in[comp.find(std::size_t(v))];
  cands.erase(std::remove_if(cands.begin(), cands.end(),
                             [&](const Candidate& c) {
                               const std::size_t r = comp.find(std::size_t(c.a));
                               return r == comp.find(std::size_t(c.b)) && odd_in[r] == 2;
                             }),
              cands.end());
  st.candidates = int(cands.size());
  if (cands.empty()) return st;

  // Match; a final component left with no odd node saved one lift less than it has joins, so its
  // longest join is dropped, banned, and the matching tried again (a few rounds, the best kept).
  std::vector<char> banned(cands.size(), 0);
  std::vector<int> best;
  int best_saved = -1, best_dropped = 0;
  for (int round = 0; round < 4; ++round) {
    const std::vector<int> picked = match(cands, banned, odd, n, o.exact_nodes);
    DisjointSets joined = comp;
    for (const int c : picked) joined.join(std::size_t(cands[std::size_t(c)].a), std::size_t(cands[std::size_t(c)].b));
    std::vector<char> matched(n, 0);
    for (const int c : picked)
      matched[std::size_t(cands[std::size_t(c)].a)] = matched[std::size_t(cands[std::size_t(c)].b)] = 1;
    std::map<std::size_t, int> odd_left, longest;
    for (const int v : odd)
      if (!matched[std::size_t(v)]) ++odd_left[joined.find(std::size_t(v))];
    for (const int c : picked) {
      const std::size_t r = joined.find(std::size_t(cands[std::size_t(c)].a));
      const auto it = longest.find(r);
      if (it == longest.end() || cands[std::size_t(c)].length > cands[std::size_t(it->second)].length) longest[r] = c;
    }
    std::vector<int> kept;
    int dropped = 0;
    for (const int c : picked) {
      const std::size_t r = joined.find(std::size_t(cands[std::size_t(c)].a));
      if (odd_left[r] == 0 && longest[r] == c) {
        banned[std::size_t(c)] = 1;
        ++dropped;
      } else {
        kept.push_back(c);
      }
    }
    if (int(kept.size()) > best_saved) best = kept, best_saved = int(kept.size()), best_dropped = dropped;
    if (dropped == 0) break;
  }
  st.dropped = best_dropped;
  for (const int c : best) {
    const auto& k = cands[std::size_t(c)];
    g.edges.push_back({k.a, k.b, {g.nodes[std::size_t(k.a)], g.nodes[std::size_t(k.b)]}});
    ++st.joins;
    st.joined_mm += k.length;
  }
  return st;
}

}  // namespace aisketch
