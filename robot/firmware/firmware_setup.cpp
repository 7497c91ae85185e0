#include "robot/firmware/firmware_setup.hpp"

namespace aisketch {

FirmwareSetup firmware_setup(const RobotProfile& profile) {
  const FirmwareSettings& fw = profile.firmware_settings;
  FirmwareSetup s;
  s.max_feed = profile.gcode.max_feedrate;
  s.joint_unit_deg = profile.gcode.joint_unit_deg;
  s.work_mode = profile.gcode.work_mode;
  s.g0_accel = fw.g0_accel.value;
  s.board_g0_accel = fw.board_g0_accel_or_fresh();
  s.saves_g0_accel = fw.needs_save();
  s.pen_down_base_accel = fw.pen_down_base_accel.value;
  s.pen_down_arm_accel = fw.pen_down_arm_accel.value;
  s.draw_speed_mm_s = profile.motion.draw_speed_mm_s.value;
  s.travel_speed_mm_s = profile.motion.travel_speed_mm_s.value;
  s.clearance_mm = profile.pen_clearance_mm;
  return s;
}

}  // namespace aisketch
