// How long a uArm Swift Pro on firmware 4.10 (Grbl 0.9j) takes to run a G-code file, and which lines it
// refuses: every line through the firmware's interpretation (robot/firmware/firmware_interpreter.hpp: pieces,
// whole steps, F and acceleration rules) into the 18-slot look-ahead ring (robot/firmware/grbl_planner.hpp),
// zero-step pieces dropped. Optionally the board's
// CPU (per line and per piece; a block the stepper reaches before the next piece is planned runs on
// the look-ahead it had, and a stepper that runs dry waits for the next full ring) and a host that
// keeps only `window` lines in flight (the firmware answers a motion only once the arm is idle, so the
// arm stops after every window). Times in seconds.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/firmware/firmware_interpreter.hpp"

namespace aisketch {

struct FirmwareCpu {
  double line_s = 0.0;   // parsing, settings and the start-point kinematics of one line
  double piece_s = 0.0;  // inverse kinematics and planning of one mc_line piece
  // The ATmega2560 at 16 MHz, measured in simavr (fwsim's README): 3.07 ms per line, 4.69 ms per piece.
  static FirmwareCpu avr() { return {3.07e-3, 4.69e-3}; }
};

struct FirmwareModel {
  // units/s², what $120–$122 hold before the file (M204 A changes it); empty: the drawing's
  // FirmwareSetup::board_g0_accel (what the profile records of the board, else a fresh board's 10).
  std::optional<double> g0_accel;
  FirmwareCpu cpu;               // zero: the board plans infinitely fast
  int window = 0;                // 0: the host streams ahead and the ring stays full
  std::optional<Vec3> start_mm;  // tool position at power-up (the step origin); empty: profile.home_mm
  bool record_blocks = false;    // keep every executed block (FirmwareEstimate::blocks_run), for the arm's motion
};

// One block as the stepper ran it: joint-linear from from_steps to to_steps (absolute steps from the
// power-up pose), starting at start_s on the arm's clock; its ramp is grbl_block_ramp(length,
// entry_sqr, exit, nominal_sqr, accel) (units, units/min, units/min²; robot/firmware/grbl_planner.hpp).
struct RunBlock {
  int line_no = 0;
  double start_s = 0.0, seconds = 0.0;
  double length = 0.0, entry_sqr = 0.0, exit = 0.0, nominal_sqr = 0.0, accel = 0.0;
  std::array<std::int32_t, 3> from_steps{0, 0, 0}, to_steps{0, 0, 0};
};

// What a file does to the board's EEPROM (fwsim's `board_wear`): lines that saved a setting (`M204 A`,
// `$N=`), the bytes they changed, how many of those lines come after the first move, and the M204
// accelerations outside the documented A = 0~5.
struct BoardWear {
  int setting_saves = 0;
  int eeprom_byte_writes = 0;
  int saves_after_first_move = 0;
  int m204_count = 0, m204_outside_documented = 0;
  double m204_min = 0.0, m204_max = 0.0;
};

struct FirmwareEstimate {
  double total_s = 0.0;
  double motion_s = 0.0;  // stepper busy
  double idle_s = 0.0;    // the arm standing still waiting for the board or the host
  // Motion lines at the drawing height: within FirmwareSetup::kOnPaperMm of the lowest height the file
  // reaches above the paper's plane (tilted or not; a user's file may press the pen below the plane).
  double pen_down_s = 0.0;
  double cpu_busy_s = 0.0;
  int blocks = 0, moves = 0;
  int blocks_on_short_lookahead = 0;   // CPU model: blocks the stepper reached before the next piece
  std::vector<int> line_no;            // one entry per motion line that moved, in file order
  std::vector<double> line_s;          // its time
  std::vector<double> line_peak_mm_s;  // the tool's top speed on it (mm/s, from the blocks' top speeds)
  std::vector<double> line_peak_feed;  // the joints' top speed on it (units/min, what F caps)
  std::vector<double> ready_s;  // per file line: when the board has planned it and takes the next one from its buffer
  std::vector<FirmwareError> errors;
  std::vector<RunBlock> blocks_run;  // with FirmwareModel::record_blocks, in the order they ran
  int long_lines = 0;                // lines of 50 or more characters after the "#n" (they overrun the board's slot)
  BoardWear board_wear;
};

// Throws std::invalid_argument for a profile whose dialect is not uarm_swift_pro_4.
FirmwareEstimate estimate_firmware_time(const std::string& gcode, const RobotProfile& profile,
                                        const FirmwareModel& model = {});

// What the arm takes for this G-code: the firmware 4.10 model's total with the board's CPU
// (FirmwareCpu::avr), for uarm_swift_pro_4 profiles; nullopt for dialects the model does not cover.
std::optional<double> seconds_on_board(const std::string& gcode, const RobotProfile& profile);

}  // namespace aisketch
