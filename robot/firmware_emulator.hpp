// A uArm Swift Pro firmware 4.x on a pseudo-terminal, for tests and `--port emulator`: the `#n …`
// line format and its 50-character limit, `$n ok` for a motion only once it has been executed, a
// 20-line motion queue answering E23 when full, E22 for targets out of reach (kinematics model), motion
// times from the firmware time model, P2220 position reports, and injected faults.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct EmulatorFaults {
  int corrupt_line = -1;         // the first time this id arrives, one byte of it is dropped
  double reply_delay_s = 0.0;    // every reply waits this long
  int disconnect_after = -1;     // close the port after acknowledging this id
  int power_loss_at = -1;        // answer E24 to this id and stop
  int busy_at = -1;              // answer E23 to this id (and to what follows for 50 ms), once
  bool garbage_at_start = false; // noise before the ready line
};

struct EmulatorOptions {
  double time_scale = 1.0;  // 0.01: motions run 100× faster than on the arm
  int queue_lines = 20;
  int max_line_chars = 50;
  EmulatorFaults faults;
};

// A straight tool move the emulated arm executed.
struct ExecutedMove {
  int id = 0;
  Vec3 from{0, 0, 0}, to{0, 0, 0};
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
  bool disconnected() const;
  // After a disconnect: the same arm (position, history) on a fresh pseudo-terminal, without the
  // disconnect fault; returns the new device.
  const std::string& reconnect();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
