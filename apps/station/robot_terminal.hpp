// The small process beside the arm: registers with a station server over HTTP, takes the next
// chosen job's G-code, streams it to the arm (or the built-in emulator) and reports progress back.
// Its own unfinished job comes back first after it (or the server) was away, and resumes from the
// last acknowledged line with the pen lifted; a cancel from the server aborts the stream.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "apps/pipeline/data_paths.hpp"
#include "robot/firmware/firmware_emulator.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch {

struct TerminalOptions {
  std::string server = "http://127.0.0.1:8080";
  std::string name = "arm-1";     // the identity a returning terminal is known by
  std::string port = "emulator";  // serial device, or "emulator"
  std::string profile = kDefaultRobot;
  std::string token;            // the station's terminal token, sent as "Authorization: Bearer …"
  double emulator_speed = 1.0;  // with the emulator: run this many times faster than the arm
  double poll_s = 1.0;
  double report_period_s = 0.25;
  int reconnects = 3;  // per job, after the arm's link drops
  int max_jobs = -1;   // stop after this many jobs (-1: run until stopped)
  // Where the terminal keeps its job's last acknowledged line (rewritten at every acknowledgement), so
  // that after a crash it resumes exactly where the arm stopped, not where it last told the server.
  std::string state_file;
  DriverOptions driver;
};

struct TerminalEvent {
  std::string job, what;  // what: "start", "resume", "progress", "done", "failed", "cancelled", "paused", "server"
  StreamProgress progress;
  std::string message;
};

// Throws InputError for a bad name, profile or server address.
void validate_terminal_options(const TerminalOptions& options);

class RobotTerminal {
 public:
  RobotTerminal(TerminalOptions options, std::function<void(const TerminalEvent&)> on_event = {});
  ~RobotTerminal();
  RobotTerminal(const RobotTerminal&) = delete;
  RobotTerminal& operator=(const RobotTerminal&) = delete;

  // Opens the arm's port and waits for its ready line; throws InputError naming the port.
  void connect_arm();
  // Serves jobs until `stop` (the current job is aborted, left for resuming) or max_jobs; returns
  // the number of jobs finished (done, failed or cancelled).
  int run(const std::atomic<bool>& stop);
  // The emulated arm, when port is "emulator".
  const FirmwareEmulator* emulator() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
