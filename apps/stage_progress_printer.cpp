#include "apps/stage_progress_printer.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

namespace aisketch {

namespace {

constexpr auto kQuietStart = std::chrono::seconds(2);  // stages shorter than this print no counts
constexpr auto kPrintEvery = std::chrono::seconds(1);
constexpr unsigned kGraceSeconds = 2;                   // after a stop request, before the hard exit

volatile std::sig_atomic_t g_stop = 0;

extern "C" void aisketch_on_grace_expired(int) { _exit(130); }

extern "C" void aisketch_on_stage_interrupt(int) {
  if (g_stop) _exit(130);  // a second Ctrl-C ends at once
  g_stop = 1;
  std::signal(SIGALRM, aisketch_on_grace_expired);
  alarm(kGraceSeconds);
}

}  // namespace

void install_interrupt_handlers() {
  static const bool installed = [] {
    std::signal(SIGINT, aisketch_on_stage_interrupt);
    std::signal(SIGTERM, aisketch_on_stage_interrupt);
    return true;
  }();
  (void)installed;
}

void throw_if_interrupted() {
  if (g_stop) {
    alarm(0);  // stopping cleanly now: the grace timer is not needed
    throw Interrupted();
  }
}

StageProgressPrinter::StageProgressPrinter(int stage_count, bool quiet) : stage_count_(stage_count), quiet_(quiet) {}

void StageProgressPrinter::begin(const std::string& stage) {
  throw_if_interrupted();
  name_ = stage;
  started_ = last_print_ = std::chrono::steady_clock::now();
  if (!quiet_) std::cerr << "[" << ++stage_ << "/" << stage_count_ << "] " << stage << std::endl;
}

StageProgress StageProgressPrinter::within() {
  return [this](std::size_t done, std::size_t total) { report(done, total); };
}

void StageProgressPrinter::report(std::size_t done, std::size_t total) {
  throw_if_interrupted();
  if (quiet_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - started_ < kQuietStart || now - last_print_ < kPrintEvery) return;
  last_print_ = now;
  const double elapsed = std::chrono::duration<double>(now - started_).count();
  const double share = double(done) / double(total);
  char line[160];
  if (share > 0.0) {
    std::snprintf(line, sizeof line, "      %s %zu/%zu (%.0f%%), about %.0f s left", name_.c_str(), done, total, 100.0 * share,
                  elapsed * (1.0 - share) / share);
  } else {
    std::snprintf(line, sizeof line, "      %s 0/%zu", name_.c_str(), total);
  }
  std::cerr << line << std::endl;
}

}  // namespace aisketch
