// A test fixture of the default robot profile (uArm Swift Pro 4.x) and its arm, with the paper's
// height and the pen's clearance height above it (mm): what the robot tests that move the pen
// between the paper and clearance share.
#pragma once

#include <gtest/gtest.h>

#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch::testing {

class DefaultArm : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(default_profile());
  UarmKinematics arm{profile};
  double paper = profile.paper.z_mm;
  double clear = profile.paper.z_mm + profile.pen_clearance_mm;
};

}  // namespace aisketch::testing
