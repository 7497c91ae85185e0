// What firmware 4.10 runs one drawing with, derived once from the profile: the board's constants as
// the profile states them (a 4.x profile that contradicts firmware 4.10's is refused when it is read,
// kinematics/robot_profile.cpp), the G0 acceleration the drawing runs at and whether it must save it,
// the joint accelerations a pen-down G0 may reach, the tool speeds the feeds are tuned to, the pen-up
// clearance, and the one height that tells drawing from travel. The writer (robot/gcode/uarm_gcode.hpp:
// its feed tuning, G0 choice and hop heights), the ordering's pen-up cost, the time estimator, the
// lower bound, the arm's motion and the emulator all read it, so none of them takes a number of the
// firmware's from the profile on its own. The interpreter alone keeps firmware 4.10's own constants
// (kinematics/firmware_constants.hpp): it is the board, which caps F at 100 whatever a profile says.
// Units: joint units of joint_unit_deg (80°); feeds units/min; accelerations units/s²; speeds mm/s;
// heights mm.
#pragma once

#include "kinematics/firmware_constants.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct FirmwareSetup {
  double max_feed = firmware::kMaxFeed;                      // the F every line is clamped to (G0 and G1)
  double joint_unit_deg = firmware::kDegPerUnit;             // one unit of F's joint speed
  double junction_deviation = firmware::kJunctionDeviation;  // $11 on a board this project never set
  int work_mode = 3;                                         // M2400 S<mode>: the pen holder
  double g0_accel = firmware::kDocumentedMaxG0Accel;         // every G0 of the drawing (its M204 A)
  double board_g0_accel = firmware::kFreshBoardG0Accel;      // what $120–$122 hold before the file
  bool saves_g0_accel = true;  // the file saves g0_accel (M204 A) before its first move where a G0 needs it
  double pen_down_base_accel = firmware::kDocumentedMaxG0Accel;  // a pen-down G0 drives the base at most this
  double pen_down_arm_accel = firmware::kDocumentedMaxG0Accel;   // ... and each arm joint
  double draw_speed_mm_s = 0;    // the tool's cap pen down, which the feeds are tuned to
  double travel_speed_mm_s = 0;  // ... pen up
  double clearance_mm = 0;       // the pen-up hop's height above the paper

  // A point this close to the paper is on it (mm): a line between two such points draws, a sample of
  // the arm's motion this close is pen down, and the safety check of that motion allows this much
  // (robot/motion/safety_check.hpp). Written points are at 0.01 mm, whole steps put the tip a few
  // hundredths off, and the lowest hop is clearance_mm up.
  static constexpr double kOnPaperMm = 0.1;
};

FirmwareSetup firmware_setup(const RobotProfile& profile);

}  // namespace aisketch
