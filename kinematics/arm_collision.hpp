// Collision checks with FCL: the arm's links and tool head as capsules, the pen as a thin capsule,
// against the workcell obstacles (boxes, cylinders) and the table below the paper.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"

namespace aisketch {

struct CollisionHit {
  std::string part;      // "lower arm", "upper arm", "tool head", "pen"
  std::string obstacle;  // an obstacle's name, or "table"
  std::string describe() const { return part + " hits " + (obstacle == "table" ? "the table" : "'" + obstacle + "'"); }
};

class ArmCollisionChecker {
 public:
  explicit ArmCollisionChecker(const RobotProfile& profile);
  ArmCollisionChecker(ArmCollisionChecker&&) noexcept;
  ~ArmCollisionChecker();

  bool has_obstacles() const;
  // The first part that touches something at this pose. The pen tip may touch the table (it draws).
  std::optional<CollisionHit> check(const JointAngles& q) const;
  // A straight tool move sampled every step_mm (unreachable samples are the kinematics' business).
  std::optional<CollisionHit> check_segment(const Vec3& from, const Vec3& to, double step_mm = 1.0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
