// Progress on stderr for the plan pipeline: "[5/7] time" as each stage starts, then, in a stage that
// runs longer than two seconds, a line a second: "      time 1200/5000 (24%), about 9 s left" where
// the stage reports counts, "      write: 14 s so far" where it does not. Ctrl-C (SIGINT) or SIGTERM
// stops a stage at its next report by throwing Interrupted (apps/commands/stop_signal.hpp).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/progress.hpp"

namespace aisketch {

class StageProgressPrinter {
 public:
  // stages: every stage the command declares, in order. A stage run again (the time budget's
  // retries) shows its own number again, "(again)"; one not declared is announced past the count.
  StageProgressPrinter(std::vector<std::string> stages, bool quiet);
  ~StageProgressPrinter();
  StageProgressPrinter(const StageProgressPrinter&) = delete;
  StageProgressPrinter& operator=(const StageProgressPrinter&) = delete;

  // Announces the next stage and restarts the clock its ETA is measured from.
  void begin(const std::string& stage);
  // The callback the current stage reports to (from any one thread); throws Interrupted once a stop
  // was asked for.
  StageProgress within();

 private:
  void tick();  // the printing thread: one line a second while a stage runs long
  std::vector<std::string> stages_;
  int stage_ = 0;
  bool quiet_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::string name_;
  std::chrono::steady_clock::time_point started_;
  std::atomic<std::size_t> done_{0}, total_{0};
  std::thread ticker_;
};

}  // namespace aisketch
