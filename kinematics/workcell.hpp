// Maps the paper frame (u right, v down from the drawing's top-left, mm) to the robot frame and back.
// The drawing's top lies away from the base and its left on the arm's left (+y), so it reads upright
// from behind the arm. Heights are taken from the paper's plane (level unless calibrated), so a drawing
// follows a tilted paper.
#pragma once

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

class Workcell {
 public:
  explicit Workcell(const RobotProfile& profile)
      : paper_(profile.paper), lift_mm_(profile.pen_lift_mm), home_(profile.home_mm) {}

  Vec3 paper_to_robot(const Vec2& uv, double height_above_paper_mm = 0.0) const {
    const double x = paper_.x_mm[1] - uv.y(), y = paper_.y_mm[1] - uv.x();
    return Vec3(x, y, paper_.z_at(x, y) + height_above_paper_mm);
  }
  // How far a robot-frame point lies above the paper under it (mm).
  double height_above_paper(const Vec3& xyz) const { return xyz.z() - paper_.z_at(xyz.x(), xyz.y()); }
  Vec2 robot_to_paper(const Vec3& xyz) const { return Vec2(paper_.y_mm[1] - xyz.y(), paper_.x_mm[1] - xyz.x()); }

  double paper_width_mm() const { return paper_.width_mm(); }
  double paper_height_mm() const { return paper_.height_mm(); }
  double pen_lift_mm() const { return lift_mm_; }
  const Vec3& home() const { return home_; }
  Vec2 home_on_paper() const { return robot_to_paper(home_); }

 private:
  PaperArea paper_;
  double lift_mm_;
  Vec3 home_;
};

}  // namespace aisketch
