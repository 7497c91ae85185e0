#include "apps/commands/stage_progress_printer.hpp"

#include <algorithm>

#include <cstdio>
#include <iostream>

#include "apps/commands/stop_signal.hpp"

namespace aisketch {

namespace {

constexpr auto kQuietStart = std::chrono::seconds(2);  // stages shorter than this print nothing more
constexpr auto kPrintEvery = std::chrono::seconds(1);

}  // namespace

StageProgressPrinter::StageProgressPrinter(std::vector<std::string> stages, bool quiet)
    : stages_(std::move(stages)), quiet_(quiet) {
  if (!quiet_) ticker_ = std::thread([this] { tick(); });
}

StageProgressPrinter::~StageProgressPrinter() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void StageProgressPrinter::begin(const std::string& stage) {
  throw_if_interrupted();
  std::lock_guard lock(mutex_);
  name_ = stage;
  started_ = std::chrono::steady_clock::now();
  done_ = 0;
  total_ = 0;
  const auto at = std::find(stages_.begin(), stages_.end(), stage);
  const int index = at == stages_.end() ? std::max(stage_ + 1, int(stages_.size()) + 1) : int(at - stages_.begin()) + 1;
  const bool again = index <= stage_;
  stage_ = std::max(stage_, index);
  if (!quiet_)
    std::cerr << "[" << index << "/" << std::max(int(stages_.size()), index) << "] " << stage
              << (again ? " (again)" : "") << std::endl;
}

StageProgress StageProgressPrinter::within() {
  return [this](std::size_t done, std::size_t total) {
    throw_if_interrupted();
    done_ = done;
    total_ = total;
  };
}

void StageProgressPrinter::tick() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, kPrintEvery, [this] { return stopping_; });
    if (stopping_ || name_.empty()) continue;
    const auto elapsed = std::chrono::steady_clock::now() - started_;
    if (elapsed < kQuietStart) continue;
    const double seconds = std::chrono::duration<double>(elapsed).count();
    const std::size_t done = done_, total = total_;
    char line[200];
    if (total > 0 && done > 0) {
      const double share = double(done) / double(total);
      std::snprintf(line, sizeof line, "      %s %zu/%zu (%.0f%%), about %.0f s left", name_.c_str(), done, total,
                    100.0 * share, seconds * (1.0 - share) / share);
    } else {
      std::snprintf(line, sizeof line, "      %s: %.0f s so far", name_.c_str(), seconds);
    }
    std::cerr << line << std::endl;
  }
}

}  // namespace aisketch
