#include "robot/firmware/rapid_moves.hpp"

#include <algorithm>
#include <cmath>

namespace aisketch {

namespace {

JointAngles lerp(const JointAngles& a, const JointAngles& b, double s) {
  return {a.base + s * (b.base - a.base), a.lower + s * (b.lower - a.lower), a.upper + s * (b.upper - a.upper)};
}

double horizontal(const Vec3& a, const Vec3& b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

}  // namespace

std::optional<Vec3> rapid_point(const UarmKinematics& arm, const Vec3& a, const Vec3& b, double s) {
  const auto qa = arm.inverse(a), qb = arm.inverse(b);
  if (!qa || !qb) return std::nullopt;
  return arm.forward(lerp(*qa, *qb, s));
}

bool rapid_is_safe(const UarmKinematics& arm, const RobotProfile& profile, const Vec3& a, const Vec3& b) {
  if (!profile.obstacles.empty()) return false;
  JointAngles qa, qb;
  if (arm.solve(a, qa) != LimitViolation::None || arm.solve(b, qb) != LimitViolation::None) return false;
  const PaperArea& paper = profile.paper;
  const double clear_above = profile.pen_clearance_mm, clear = paper.z_max() + clear_above;
  auto breaks_a_rule = [&](double s) {
    const Vec3 p = arm.forward(lerp(qa, qb, s));
    const double above = p.z() - paper.z_at(p.x(), p.y());
    if (above < -kRapidPaperTolMm) return true;
    // Below clearance the pen may only be rising from, or falling onto, the spot it touches there.
    return above < clear_above - kRapidPaperTolMm && std::min(horizontal(p, a), horizontal(p, b)) > kRapidSmearMm;
  };
  // Samples at most 0.25 mm of the straight line apart; an interval that comes within that of
  // clearance height is walked again at 1/32 of its length, so a crossing is not stepped over.
  const int n = std::max(16, int(std::ceil((b - a).norm() / 0.25)));
  constexpr int kFine = 32;
  double z_prev = arm.forward(qa).z();
  for (int i = 1; i <= n; ++i) {
    const double s1 = double(i) / n;
    const double z = arm.forward(lerp(qa, qb, s1)).z();
    if (std::min(z, z_prev) < clear + 0.25) {
      for (int k = 0; k <= kFine; ++k) {
        if (breaks_a_rule((i - 1 + double(k) / kFine) / n)) return false;
      }
    }
    z_prev = z;
  }
  return true;
}

bool rapid_draws_straight(const UarmKinematics& arm, const Vec3& a, const Vec3& b, double bow_mm) {
  JointAngles qa, qb;
  if (arm.solve(a, qa) != LimitViolation::None || arm.solve(b, qb) != LimitViolation::None) return false;
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const int n = std::max(8, int(std::ceil(std::sqrt(len2) / 0.5)));
  for (int i = 1; i < n; ++i) {
    const Vec3 p = arm.forward(lerp(qa, qb, double(i) / n));
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    if ((p - (a + t * ab)).norm() > bow_mm) return false;
  }
  return true;
}

std::optional<std::array<double, 3>> rapid_joint_accels(const UarmKinematics& arm, const Vec3& a, const Vec3& b,
                                                        double g0_accel) {
  JointAngles qa, qb;
  if (arm.solve(a, qa) != LimitViolation::None || arm.solve(b, qb) != LimitViolation::None) return std::nullopt;
  const Vec3 d(std::abs(qb.lower - qa.lower), std::abs(qb.upper - qa.upper), std::abs(qb.base - qa.base));
  const double most = d.maxCoeff();
  if (most <= 0) return std::array<double, 3>{0.0, 0.0, 0.0};
  return std::array<double, 3>{g0_accel * d[0] / most, g0_accel * d[1] / most, g0_accel * d[2] / most};
}

bool rapid_draw_within_accel(const UarmKinematics& arm, const FirmwareSetup& setup, const Vec3& a, const Vec3& b) {
  const auto acc = rapid_joint_accels(arm, a, b, setup.g0_accel);
  if (!acc) return false;
  constexpr double kSlack = 1e-9;
  return (*acc)[0] <= setup.pen_down_arm_accel + kSlack && (*acc)[1] <= setup.pen_down_arm_accel + kSlack &&
         (*acc)[2] <= setup.pen_down_base_accel + kSlack;
}

}  // namespace aisketch
