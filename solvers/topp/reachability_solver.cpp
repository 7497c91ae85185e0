#include "solvers/topp/reachability_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aisketch {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Bounds on u at stage i for a given x, from the rows and from landing inside [0, next_hi].
struct UBounds {
  double lo = -kInf, hi = kInf;
};

UBounds u_bounds(const std::vector<PhaseRow>& rows, double x, double ds, double next_hi) {
  UBounds b;
  for (const PhaseRow& r : rows) {
    const double lo = r.lo - r.b * x, hi = r.hi - r.b * x;  // lo ≤ a·u ≤ hi
    if (std::abs(r.a) < 1e-15) {
      if (lo > 1e-12 || hi < -1e-12) return {1, -1};  // infeasible whatever u is
      continue;
    }
    const double u1 = lo / r.a, u2 = hi / r.a;
    b.lo = std::max(b.lo, std::min(u1, u2));
    b.hi = std::min(b.hi, std::max(u1, u2));
  }
  if (ds > 0) {  // 0 ≤ x + 2·ds·u ≤ next_hi
    b.lo = std::max(b.lo, -x / (2 * ds));
    b.hi = std::min(b.hi, (next_hi - x) / (2 * ds));
  }
  return b;
}

bool feasible(const std::vector<PhaseRow>& rows, double x, double ds, double next_hi) {
  const UBounds b = u_bounds(rows, x, ds, next_hi);
  return b.lo <= b.hi + 1e-12 * (1 + std::abs(b.hi));
}

}  // namespace

PhaseProfile solve_reachability(const PhaseConstraints& c) {
  const std::size_t n = c.s.size();
  PhaseProfile p;
  if (n == 0) return p;
  std::vector<double> hi(n, 0.0);  // controllable set [0, hi[i]]
  hi[n - 1] = 0.0;
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = c.s[i + 1] - c.s[i];
    double top = std::max(0.0, c.x_max[i]);
    if (feasible(c.rows[i], top, ds, hi[i + 1])) {
      hi[i] = top;
      continue;
    }
    double lo = 0.0;
    if (!feasible(c.rows[i], 0.0, ds, hi[i + 1])) {
      hi[i] = 0.0;  // numerically tight: stop here
      continue;
    }
    for (int it = 0; it < 60 && top - lo > 1e-12 * (1 + top); ++it) {
      const double mid = 0.5 * (lo + top);
      (feasible(c.rows[i], mid, ds, hi[i + 1]) ? lo : top) = mid;
    }
    hi[i] = lo;
  }
  p.x.assign(n, 0.0);
  p.u.assign(n > 0 ? n - 1 : 0, 0.0);
  p.t.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double ds = c.s[i + 1] - c.s[i];
    const double x = std::min(p.x[i], hi[i]);
    const UBounds b = u_bounds(c.rows[i], x, ds, hi[i + 1]);
    double u = std::isfinite(b.hi) ? b.hi : 0.0;
    if (b.lo > b.hi) u = b.lo;  // a tiny inconsistency from rounding: brake as hard as allowed
    p.u[i] = u;
    p.x[i + 1] = std::clamp(x + 2 * ds * u, 0.0, hi[i + 1]);
    const double v = std::sqrt(x) + std::sqrt(p.x[i + 1]);
    p.t[i + 1] = p.t[i] + (v > 0 ? 2 * ds / v : 0.0);
  }
  return p;
}

}  // namespace aisketch
