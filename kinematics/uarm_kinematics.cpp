#include "kinematics/uarm_kinematics.hpp"

#include <cmath>
#include <numbers>

namespace aisketch {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

bool within(double x, const std::array<double, 2>& r) { return x >= r[0] && x <= r[1]; }
}  // namespace

std::string to_string(LimitViolation v) {
  switch (v) {
    case LimitViolation::None: return "none";
    case LimitViolation::Unreachable: return "out of reach";
    case LimitViolation::Base: return "base angle limit";
    case LimitViolation::LowerArm: return "lower-arm angle limit";
    case LimitViolation::UpperArm: return "upper-arm angle limit";
    case LimitViolation::ElbowInterior: return "elbow angle limit";
    case LimitViolation::Frame: return "outside the arm's frame (y below its minimum)";
  }
  return "unknown";
}

Vec3 UarmKinematics::forward(const JointAngles& q) const {
  const double a = q.lower * kDeg, b = q.upper * kDeg, phi = (q.base - 90.0) * kDeg;
  const double r =
      g_.lower_arm_mm * std::cos(a) + g_.upper_arm_mm * std::cos(b) + g_.base_to_shoulder_mm + g_.tool_front_mm;
  const double z =
      g_.lower_arm_mm * std::sin(a) - g_.upper_arm_mm * std::sin(b) + g_.shoulder_height_mm - g_.tool_height_mm;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}

std::optional<JointAngles> UarmKinematics::inverse(const Vec3& p) const {
  const double A = g_.lower_arm_mm, B = g_.upper_arm_mm;
  const double rp = std::hypot(p.x(), p.y()) - g_.tool_front_mm - g_.base_to_shoulder_mm;
  const double hp = p.z() + g_.tool_height_mm - g_.shoulder_height_mm;
  const double d2 = rp * rp + hp * hp, d = std::sqrt(d2);
  if (!std::isfinite(d) || d < 1e-9) return std::nullopt;
  const double ca = (d2 + A * A - B * B) / (2.0 * A * d);
  const double cb = (d2 + B * B - A * A) / (2.0 * B * d);
  if (std::abs(ca) > 1.0 || std::abs(cb) > 1.0) return std::nullopt;
  const double elevation = std::atan2(hp, rp);
  JointAngles q;
  q.lower = (elevation + std::acos(ca)) / kDeg;
  q.upper = (std::acos(cb) - elevation) / kDeg;
  q.base = std::atan2(p.y(), p.x()) / kDeg + 90.0;
  return q;
}

LimitViolation UarmKinematics::check(const JointAngles& q) const {
  if (!std::isfinite(q.base) || !std::isfinite(q.lower) || !std::isfinite(q.upper)) return LimitViolation::Unreachable;
  if (!within(q.base, limits_.base)) return LimitViolation::Base;
  if (!within(q.lower, limits_.lower_arm)) return LimitViolation::LowerArm;
  if (!within(q.upper, limits_.upper_arm)) return LimitViolation::UpperArm;
  if (!within(180.0 - q.lower - q.upper, limits_.elbow_interior)) return LimitViolation::ElbowInterior;
  if (limits_.min_y_mm && forward(q).y() < *limits_.min_y_mm - 1e-9) return LimitViolation::Frame;
  return LimitViolation::None;
}

LimitViolation UarmKinematics::solve(const Vec3& tool_mm, JointAngles& q) const {
  auto sol = inverse(tool_mm);
  if (!sol) return LimitViolation::Unreachable;
  q = *sol;
  return check(q);
}

Eigen::Matrix3d UarmKinematics::jacobian(const JointAngles& q) const {
  const double a = q.lower * kDeg, b = q.upper * kDeg, phi = (q.base - 90.0) * kDeg;
  const double A = g_.lower_arm_mm, B = g_.upper_arm_mm;
  const double r = A * std::cos(a) + B * std::cos(b) + g_.base_to_shoulder_mm + g_.tool_front_mm;
  const double dr_da = -A * std::sin(a), dr_db = -B * std::sin(b);
  const double dz_da = A * std::cos(a), dz_db = -B * std::cos(b);
  Eigen::Matrix3d J;
  J << -r * std::sin(phi), dr_da * std::cos(phi), dr_db * std::cos(phi), r * std::cos(phi), dr_da * std::sin(phi),
      dr_db * std::sin(phi), 0.0, dz_da, dz_db;
  return J;
}

}  // namespace aisketch
