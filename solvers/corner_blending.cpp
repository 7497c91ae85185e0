#include "solvers/corner_blending.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

namespace {

struct Piece {
  bool arc = false;
  Vec2 a, b;  // line: from a to b; arc: from a to b around centre
  Vec2 centre{0, 0};
  double radius = 0, start_angle = 0, sweep = 0;
  double length() const { return arc ? radius * std::abs(sweep) : (b - a).norm(); }
  Vec2 at(double t) const {  // t in [0, length]
    if (!arc) {
      const double L = length();
      return L > 0 ? Vec2(a + (b - a) * (t / L)) : a;
    }
    const double ang = start_angle + (sweep > 0 ? 1 : -1) * t / radius;
    return centre + radius * Vec2(std::cos(ang), std::sin(ang));
  }
};

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

}  // namespace

SampledPath blend_and_sample(const std::vector<Vec2>& input, double max_dev, double max_ds) {
  std::vector<Vec2> pts;
  for (const Vec2& p : input)
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  SampledPath out;
  if (pts.empty()) return out;
  if (pts.size() == 1) {
    out.s = {0.0};
    out.p = {pts[0]};
    out.knot = {1};
    return out;
  }
  const std::size_t n = pts.size();
  // Tangent length at each interior vertex, at most half of each neighbouring segment.
  std::vector<double> tangent(n, 0.0), radius(n, 0.0), turn(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Vec2 u = (pts[i] - pts[i - 1]).normalized(), v = (pts[i + 1] - pts[i]).normalized();
    const double phi = std::atan2(cross(u, v), u.dot(v));  // signed turning angle
    turn[i] = phi;
    const double a = std::abs(phi);
    if (a < 1e-9 || a > 3.14159) continue;  // straight on, or a reversal that no arc can blend
    const double t_max = 0.5 * std::min((pts[i] - pts[i - 1]).norm(), (pts[i + 1] - pts[i]).norm());
    const double t = std::min(max_dev / std::sin(a / 2), t_max);
    tangent[i] = t;
    radius[i] = t / std::tan(a / 2);
  }
  std::vector<Piece> pieces;
  Vec2 cursor = pts[0];
  for (std::size_t i = 1; i < n; ++i) {
    const Vec2 dir = (pts[i] - pts[i - 1]).normalized();
    const Vec2 line_end = pts[i] - dir * tangent[i];
    if ((line_end - cursor).norm() > 1e-12) pieces.push_back({false, cursor, line_end});
    cursor = line_end;
    if (i + 1 < n && tangent[i] > 0) {
      const Vec2 next_dir = (pts[i + 1] - pts[i]).normalized();
      const Vec2 arc_end = pts[i] + next_dir * tangent[i];
      const double side = turn[i] > 0 ? 1.0 : -1.0;
      const Vec2 normal(-dir.y() * side, dir.x() * side);
      Piece arc;
      arc.arc = true;
      arc.a = cursor;
      arc.b = arc_end;
      arc.radius = radius[i];
      arc.centre = cursor + normal * radius[i];
      const Vec2 from_c = cursor - arc.centre;
      arc.start_angle = std::atan2(from_c.y(), from_c.x());
      arc.sweep = turn[i];
      pieces.push_back(arc);
      cursor = arc_end;
    }
  }
  double s0 = 0;
  out.s.push_back(0.0);
  out.p.push_back(pts[0]);
  out.knot.push_back(1);
  for (const Piece& pc : pieces) {
    const double L = pc.length();
    // Arcs get at least a few samples: the joint-space curvature there is what limits the speed.
    const int m = std::max(pc.arc ? 8 : 1, int(std::ceil(L / max_ds)));
    for (int k = 1; k <= m; ++k) {
      const double t = L * k / m;
      out.s.push_back(s0 + t);
      out.p.push_back(k == m ? pc.b : pc.at(t));
      out.knot.push_back(k == m ? 1 : 0);
    }
    s0 += L;
  }
  out.p.back() = pts.back();
  return out;
}

}  // namespace aisketch
