// A uArm Swift Pro on firmware 4.10 behind a pseudo-terminal, for tests and `--port emulator`. It
// runs, in (scaled) real time, what the board does with the bytes it gets:
// - a 128-byte receive buffer that silently loses what arrives while it is full; the main loop only
//   empties it when it is not blocked in mc_line waiting for a planner slot;
// - lines parsed as the firmware does (robot/firmware/firmware_interpreter.hpp): E20/E21 for what 4.10 refuses
//   (M204 other than A…, a line of 50 or more characters), E22 for targets out of reach;
// - a 20-line command queue answering E23 when full;
// - the main loop's CPU time per line and per piece, the 17-block look-ahead planner
//   (robot/firmware/grbl_planner.hpp) and a stepper that starts when the ring is full or the main loop has
//   nothing left to do, each block timed on the plan it has when it starts;
// - `$n ok` for a G/M line only once the arm is idle (report_parse_result); P and S lines answered at once;
// - P2220 position reports (from the joint encoders, as the board reads them), `M2019` releasing the
//   motors so that a hand can move the arm (calibration: `hand`), `M17` locking them where the hand
//   left it (the board re-reads its encoders: update_motor_position);
// - an EEPROM that keeps the G0 acceleration `M204 A` saves across reconnects, starting from what the
//   profile records of the board (a fresh board's 10 otherwise), and counts the setting saves;
// - injected faults.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/firmware/firmware_interpreter.hpp"

namespace aisketch {

struct EmulatorFaults {
  int corrupt_line = -1;          // the first time this id arrives, one byte of it is dropped
  double reply_delay_s = 0.0;     // every reply waits this long
  int disconnect_after = -1;      // close the port once the motion of this id has run
  int power_loss_at = -1;         // answer E24 to this id and stop
  int busy_at = -1;               // answer E23 to this id (and to what follows for 50 ms), once
  bool garbage_at_start = false;  // noise before the ready line
};

struct EmulatorOptions {
  double time_scale = 1.0;  // 0.01: motions (and the board's CPU) run 100× faster than on the arm
  int queue_lines = FirmwareLimits::kQueueLines;
  int rx_bytes = FirmwareLimits::kRxBytes;
  int max_line_chars = 50;  // without spaces, "#n" included
  bool cpu = true;          // the ATmega2560's time per line and per piece
  EmulatorFaults faults;
  // Calibration: where the user's hand puts the pen while the motors are released, in turn; each P2220
  // asked with the motors off first moves the arm to the next one (then it stays at the last).
  std::vector<Vec3> hand;
};

// A straight tool move the emulated arm executed.
struct ExecutedMove {
  int id = 0;
  Vec3 from{0, 0, 0}, to{0, 0, 0};
};

// What the emulated board saw, in unscaled seconds.
struct EmulatorStats {
  double moving_s = 0;   // the stepper running
  double starved_s = 0;  // the stepper standing still between the first and the last block while a
                         // motion line was still to come (the host or the board's CPU too slow)
  long bytes_lost = 0;   // dropped by a full receive buffer
  int busy_replies = 0;  // E23 answers
  int blocks = 0;
  int setting_saves = 0;  // M204 A and $N= lines run: each rewrote the settings block in EEPROM
  double g0_accel = 0;    // what the EEPROM holds now
};

class FirmwareEmulator {
 public:
  FirmwareEmulator(const RobotProfile& profile, EmulatorOptions options = {});
  ~FirmwareEmulator();
  FirmwareEmulator(const FirmwareEmulator&) = delete;
  FirmwareEmulator& operator=(const FirmwareEmulator&) = delete;

  // The slave side to open as a serial port (/dev/pts/N).
  const std::string& device() const;
  std::vector<ExecutedMove> executed() const;
  Vec3 position() const;
  EmulatorStats stats() const;
  bool disconnected() const;
  // After a disconnect: the same arm (position, history) on a fresh pseudo-terminal, without the
  // disconnect fault; returns the new device.
  const std::string& reconnect();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
