#include "apps/commands/stop_signal.hpp"

#include <unistd.h>

#include <csignal>

#include "core/progress.hpp"

namespace aisketch {

namespace {

constexpr unsigned kGraceSeconds = 2;  // after a stop request, before the hard exit

std::atomic<bool> g_stop{false};  // lock-free: safe to set from the handler
volatile std::sig_atomic_t g_grace_armed = 0;
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void aisketch_on_grace_expired(int) { _exit(130); }

extern "C" void aisketch_on_stop_signal(int) {
  if (g_grace_armed) {
    if (g_stop) _exit(130);  // a second Ctrl-C ends at once
    std::signal(SIGALRM, aisketch_on_grace_expired);
    alarm(kGraceSeconds);
  }
  g_stop = true;
}

void install_handler() {
  static const bool installed = [] {
    std::signal(SIGINT, aisketch_on_stop_signal);
    std::signal(SIGTERM, aisketch_on_stop_signal);
    return true;
  }();
  (void)installed;
}

}  // namespace

std::atomic<bool>& stop_requested_on_signal() {
  install_handler();
  std::signal(SIGPIPE, SIG_IGN);
  return g_stop;
}

void install_interrupt_handlers() {
  g_grace_armed = 1;
  install_handler();
}

void throw_if_interrupted() {
  if (g_stop) {
    alarm(0);  // stopping cleanly now: the grace timer is not needed
    throw Interrupted();
  }
}

}  // namespace aisketch
