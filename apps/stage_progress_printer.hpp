// Progress on stderr for the plan pipeline: "[5/7] time" as each stage starts, then, in a stage that
// runs longer than two seconds, "      time 1200/5000 (24%), about 9 s left" at most once a second.
// Ctrl-C (SIGINT) or SIGTERM stops the stage at its next report by throwing Interrupted; a stage that
// does not report within two seconds of the signal, or a second Ctrl-C, ends the process (status 130).
#pragma once

#include <chrono>
#include <string>

#include "core/progress.hpp"

namespace aisketch {

class StageProgressPrinter {
 public:
  StageProgressPrinter(int stage_count, bool quiet);
  // Announces the next stage and restarts the clock its ETA is measured from.
  void begin(const std::string& stage);
  // The callback the current stage reports to; throws Interrupted once a stop was asked for.
  StageProgress within();

 private:
  void report(std::size_t done, std::size_t total);
  int stage_count_, stage_ = 0;
  bool quiet_;
  std::string name_;
  std::chrono::steady_clock::time_point started_, last_print_;
};

// Installs SIGINT/SIGTERM handlers that ask the running stage to stop (see above); idempotent.
void install_interrupt_handlers();
// Throws Interrupted when a stop was asked for.
void throw_if_interrupted();

}  // namespace aisketch
