// What firmware 4.10 makes of one G-code line, before any timing: the line as protocol.c leaves it
// (no spaces, '/' or comments, upper case, "#n" stripped, "$n=v" settings), its reply when the board
// refuses it (E20 unknown, E21 bad parameters, E22 out of reach, E27 motors off), and for a move the
// planner blocks mc_line hands on: a G1 cut into max(10, ⌊length·30/F⌋) Cartesian pieces from the
// step-quantised position, each piece's joint target truncated to whole steps relative to the
// power-up pose (1 unit = 6400 steps = 80°; unreachable pieces skipped), F a joint speed in units/min
// capped at 100 and the per-G1 acceleration (0.5 + 0.045·F) units/s² per joint with the base at
// most 1.3; a G0 one block at the raw F with the G0 acceleration (M204 A). Shared by the time
// estimator and the emulator, so both run the same blocks.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/firmware_constants.hpp"

namespace aisketch {

// A line the board answers with an error instead of "ok".
struct FirmwareError {
  int line_no = 0;
  std::string code;  // "E20", "E21", "E22", "E27"
  std::string why;
};

struct FirmwarePiece {
  std::array<std::int32_t, 3> steps{0, 0, 0};  // absolute target: lower arm, upper arm, base
  double feed = 0;                             // units/min
  std::array<double, 3> accel{0, 0, 0};        // units/min² per axis
  double tool_mm = 0;                          // the tool's straight travel over the piece
};

struct FirmwareLine {
  enum class Kind { Ignored, Setting, Command, Async };
  Kind kind = Kind::Ignored;  // Ignored: empty, comment or not a G/M/P/S line (no reply)
  std::string body;           // after preprocessing and without "#n"
  std::optional<int> id;      // the "#n" number
  int mode = -1;              // motion mode used: 0 G0, 1 G1, -1 none
  std::vector<FirmwarePiece> pieces;
  std::optional<FirmwareError> error;
  bool sync = false;     // waits until every queued block has run (G4, M2, M30)
  double dwell_s = 0;    // G4 P
  Vec3 target{0, 0, 0};  // commanded tool position after the line (mm)
  // A setting save (`M204 A`, `$N=V`): settings_store_global_setting rewrites the settings block in
  // the board's EEPROM, each byte whose value changes one erase/write cycle (eeprom_put_char skips the
  // others) of about 3.4 ms with interrupts off.
  bool saves_settings = false;
  int eeprom_bytes = 0;              // bytes of the setting's float it changes (stored ×3600 for 120–122)
  std::optional<double> m204_accel;  // the A of an accepted M204
};

// The firmware constants a host must respect.
struct FirmwareLimits {
  static constexpr int kLineBuffer = 80;   // protocol.c LINE_BUFFER_SIZE: a longer line overflows
  static constexpr int kCommandSlot = 50;  // a queued command's slot, "#n" stripped
  static constexpr int kQueueLines = 20;   // commands queued before E23
  static constexpr int kRxBytes = 128;     // serial receive buffer; bytes beyond it are lost
  static constexpr int kPlannerBlocks = 17;
  static constexpr double kEepromByteS = 3.4e-3;  // ATmega2560 datasheet: one EEPROM byte write
};

// The Cartesian pieces mc_line cuts a G1 of this length (mm) at feed F into: max(10, ⌊length·30/F⌋)
// with F capped at 100, bounded at 1,000,000 so that a hostile F cannot make the model allocate
// without end.
unsigned firmware_g1_pieces(double length_mm, double feed);

class FirmwareInterpreter {
 public:
  // start_mm: the tool position at power-up, which is the step origin.
  FirmwareInterpreter(const RobotProfile& profile, const Vec3& start_mm, double g0_accel = 10.0);

  // Interprets one raw line (with or without its newline); line_no names it in errors.
  FirmwareLine interpret(const std::string& raw, int line_no);

  // Junction deviation set by "$11=" (units), and the G0 acceleration (units/s²).
  double junction_deviation() const { return junction_deviation_; }
  double g0_accel() const { return g0_accel_; }
  bool motors_on() const { return motors_on_; }
  // Where the last piece handed on puts the tool (step-quantised), and the commanded position.
  Vec3 tool_mm() const;
  // The joints at absolute steps (relative to the power-up pose; fractional steps allowed, for a
  // block part-way through) and the tool there.
  JointAngles joints_at(const std::array<double, 3>& steps) const;
  Vec3 tool_at(const std::array<double, 3>& steps) const { return arm_.forward(joints_at(steps)); }
  const Vec3& commanded_mm() const { return commanded_; }

 private:
  void setting(const std::string& body, FirmwareLine& out);
  int store_setting(long n, double v);
  void execute(FirmwareLine& out, int line_no);
  void m_command(int code, FirmwareLine& out, int line_no);
  void move(int mode, const Vec3& target, FirmwareLine& out, int line_no);
  std::array<std::int32_t, 3> to_steps(const JointAngles& q) const;

  UarmKinematics arm_;
  JointAngles init_;
  std::array<std::int32_t, 3> steps_{0, 0, 0};
  Vec3 commanded_;
  double g0_accel_, initial_g0_accel_;
  double junction_deviation_ = firmware::kJunctionDeviation;
  std::vector<std::pair<long, float>> stored_;  // settings as the EEPROM holds them, where a line changed them
  double feed_ = 0.0;
  int modal_motion_ = -1;
  bool inches_ = false, relative_ = false, motors_on_ = true;
};

// The line as protocol.c leaves it; empty optional when it overflows the line buffer.
std::optional<std::string> firmware_preprocess(const std::string& raw);

}  // namespace aisketch
