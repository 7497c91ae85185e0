// How long firmware 4.x will take to run a G-code file, modelled on its grbl-style planner: each G1 is
// split into max(10, length·30/F) Cartesian pieces, each piece a joint-space block at speed F (joint
// units per minute, 1 unit = joint_unit_deg) and acceleration (0.5 + F·4.5/100)·3600 units/min², with
// junction speeds from the angle between blocks and look-ahead over the whole file; G0 is one
// joint-space block.
#pragma once

#include <string>
#include <vector>

#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct FirmwareModel {
  int min_pieces = 10;
  double pieces_per_length_over_f = 30.0;
  double junction_deviation_units = 0.02;  // grbl's junction deviation, in joint units
};

struct FirmwareEstimate {
  double total_s = 0.0;
  std::vector<int> line_no;   // one entry per motion line, in file order
  std::vector<double> line_s; // its estimated time
  int blocks = 0;
};

// Throws std::invalid_argument for a dialect it does not model or a target out of reach (naming the line).
FirmwareEstimate estimate_firmware_time(const std::string& gcode, const RobotProfile& profile, const FirmwareModel& model = {});

// Firmware 4.x top speed (joint units/s) and acceleration (units/s²) of a block at feedrate F.
struct BlockLimits {
  double speed = 0, accel = 0;
};
BlockLimits firmware_block_limits(double feedrate);

// The time of one block of `length` with entry, exit and top speeds and acceleration (any consistent units).
double block_time(double length, double v_entry, double v_exit, double v_max, double accel);

}  // namespace aisketch
