// Streams G-code to a uArm Swift Pro (firmware 4.x) over a serial port: waits for the ready line,
// keeps a bounded window of numbered lines in flight (the firmware queues at most 20 and answers a
// motion once it has run), backs off on E23 (buffer full), stops on E22/E24/E25 naming the line,
// times out on silence, pauses, resumes and aborts, and resumes after a disconnect from the last
// acknowledged line with the pen lifted first.
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct DriverOptions {
  int window = 8;                 // lines in flight
  double ready_timeout_s = 10.0;
  double reply_timeout_s = 30.0;  // silence with lines in flight longer than this stops the stream
  double busy_backoff_s = 0.05;
  int max_resends = 3;            // per line, after E20/E21 (garbled on the wire) or E23
  std::string ready_prefix = "@1";
};

struct StreamProgress {
  std::size_t lines_done = 0, lines_total = 0;
  double eta_s = 0.0;  // from the firmware time model of the lines not yet acknowledged
};

struct StreamControl {
  std::atomic<bool> pause{false}, abort{false};
};

struct StreamResult {
  bool completed = false, disconnected = false, aborted = false;
  std::size_t next_line = 0;  // index of the first line not acknowledged (resume from here)
  std::string error;          // empty when completed or aborted on request
};

// One G-code file as the driver streams it: its numbered command lines in order.
struct GcodeProgram {
  std::vector<std::string> lines;   // "#n …"
  std::vector<int> ids;
  std::vector<bool> motion;         // G0/G1
  std::vector<Vec3> target;         // tool position after each line
  std::vector<double> seconds;      // firmware-model time of each line
  // Throws std::invalid_argument naming a malformed or unnumbered line.
  static GcodeProgram parse(const std::string& text, const RobotProfile& profile);
};

class UarmDriver {
 public:
  UarmDriver(const std::string& device, const RobotProfile& profile, DriverOptions options = {});
  ~UarmDriver();

  // Reads until the firmware's ready line (garbage before it is ignored); throws on timeout.
  void wait_ready();
  // Streams lines [from, end). With lift_first, first lifts the pen where the arm stands (P2220) and
  // moves over and down to the target of line from − 1, so that nothing is drawn twice or skipped.
  StreamResult stream(const GcodeProgram& program, std::size_t from, bool lift_first, StreamControl* control = nullptr,
                      const std::function<void(const StreamProgress&)>& progress = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
