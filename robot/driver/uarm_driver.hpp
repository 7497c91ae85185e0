// Streams G-code to a uArm Swift Pro (firmware 4.10) over a serial port. Firmware 4.10 answers a G/M
// line only once the arm is idle, so the answers cannot pace the stream: lines are paced by the
// firmware model's prediction of when the board takes each one out of its receive buffer
// (robot/firmware/firmware_time_estimator.hpp, with the board's CPU), so that the planner stays fed while the
// bytes not yet taken never exceed the 128-byte receive buffer and the lines never fill the 20-line
// queue. It waits for the ready line, backs off and resends on E23 (and on E20/E21, garbled on the
// wire) when no later line has run, stops on E22/E24/E25 naming the line, times out on silence past
// the predicted end, pauses, resumes and aborts, and after a disconnect resumes where the arm stands
// (P2220) with the pen lifted first.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/firmware/firmware_vocabulary.hpp"
#include "robot/gcode/gcode_program.hpp"

namespace aisketch {

struct DriverOptions {
  int window = 16;           // lines sent and not yet taken by the board, at most (its queue holds 20)
  int rx_bytes = 112;        // bytes sent and not yet taken by the board, at most (its buffer holds 128)
  double pace_slack = 0.01;  // the board is assumed this much slower than the model (relative)
  // and this much later (seconds), so the prediction errs on the safe side. Small, since it holds back
  // the next line: a margin of 50 ms starved the look-ahead of drawings of one-block G0 lines on the
  // emulator (several times the slowdown of 20 ms), with no byte lost at either.
  double pace_margin_s = 0.02;
  double time_scale = 1.0;  // the arm's time per model second (0.01 for an emulator at 100×)
  double ready_timeout_s = 10.0;
  // With no ready line by then, a position query (P2220) is tried each second: a board this open did
  // not reset (DTR stayed up since the last close) prints none. After the boot's beep (about 1 s).
  double ready_probe_after_s = 4.0;
  double reply_timeout_s = 30.0;  // silence with lines in flight longer than this stops the stream
  double busy_backoff_s = 0.05;
  int max_resends = 3;  // per line, after E20/E21 (garbled on the wire) or E23
  std::string ready_prefix = firmware::kStartupEvent;
};

struct StreamProgress {
  std::size_t lines_done = 0, lines_total = 0;
  double eta_s = 0.0;  // from the firmware time model of the lines not yet run
};

struct StreamControl {
  std::atomic<bool> pause{false}, abort{false};
};

struct StreamResult {
  bool completed = false, disconnected = false, aborted = false;
  std::size_t next_line = 0;  // the first line not known to have run (resume from here; after a
                              // disconnect, predicted: the resume checks it against where the arm stands)
  std::string error;          // empty when completed or aborted on request
  std::string refusal;        // the arm's error code ("E22", …) when it refused a line and stopped the stream
  // Completed streams: where the joint encoders say the arm stands (P2220) and how far that is from the
  // last line's target. The board never notices a lost step; a drawing that lost some ends off target.
  std::optional<Vec3> end_position;
  std::optional<double> end_offset_mm;
  // An offset past this is reported as lost steps: the encoders read 4096 counts a turn (0.09°, about
  // 0.5 mm of tool at full reach), and the firmware's own position check (M2123) acts past 0.5°.
  static constexpr double kLostStepOffsetMm = 2.0;
  bool lost_steps() const { return end_offset_mm && *end_offset_mm > kLostStepOffsetMm; }
};

class UarmDriver {
 public:
  UarmDriver(const std::string& device, const RobotProfile& profile, DriverOptions options = {});
  ~UarmDriver();

  // Reads until the firmware's ready line (garbage before it is ignored), or, past
  // ready_probe_after_s without one, until the board answers a position query; throws on timeout.
  void wait_ready();
  // Streams lines [from, end). With lift_first, first lifts the pen where the arm stands (P2220) and
  // moves over and down to the target of line from − 1, so that nothing is drawn twice or skipped.
  StreamResult stream(const GcodeProgram& program, std::size_t from, bool lift_first, StreamControl* control = nullptr,
                      const std::function<void(const StreamProgress&)>& progress = {});
  // One control command (numbered apart from a drawing's lines) and its reply after "$n " ("ok …");
  // throws std::runtime_error when the arm refuses it or stays silent for timeout_s. Firmware 4.10
  // answers a G/M line only once the arm is idle.
  std::string command(const std::string& body, double timeout_s = 30.0);
  // Where the joint encoders say the tool is (P2220), robot frame mm.
  Vec3 position();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
