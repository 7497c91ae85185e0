// Forward and inverse kinematics of the uArm Swift Pro family (firmware conventions), with joint limits.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

// Firmware joint angles in degrees: base (90° = straight ahead along +x), θa lower arm from horizontal,
// θb upper arm below horizontal.
struct JointAngles {
  double base = 90.0, lower = 0.0, upper = 0.0;
};

enum class LimitViolation { None, Unreachable, Base, LowerArm, UpperArm, ElbowInterior, Frame };

std::string to_string(LimitViolation v);

class UarmKinematics {
 public:
  UarmKinematics(const ArmGeometry& geometry, const JointLimits& limits) : g_(geometry), limits_(limits) {}
  explicit UarmKinematics(const RobotProfile& profile) : UarmKinematics(profile.geometry, profile.limits) {}

  Vec3 forward(const JointAngles& q) const;
  // The elbow-up solution; empty when the point is out of the links' reach (limits are not applied).
  std::optional<JointAngles> inverse(const Vec3& tool_mm) const;
  LimitViolation check(const JointAngles& q) const;
  // IK and limits together: the violation, or None with q filled in.
  LimitViolation solve(const Vec3& tool_mm, JointAngles& q) const;
  // ∂tool/∂(base, θa, θb) in millimetres per radian.
  Eigen::Matrix3d jacobian(const JointAngles& q) const;

  const ArmGeometry& geometry() const { return g_; }
  const JointLimits& limits() const { return limits_; }

 private:
  ArmGeometry g_;
  JointLimits limits_;
};

}  // namespace aisketch
