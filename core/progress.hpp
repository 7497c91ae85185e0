// Work done out of a total, reported by long stages (timing, checks, the trajectory file) so that a
// caller can print counts and an ETA. The callback may throw to stop the stage (Ctrl-C); stages call
// it between units of work, never with locks held or files half written.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>

namespace aisketch {

using StageProgress = std::function<void(std::size_t done, std::size_t total)>;

// Thrown through a stage when the user asked to stop (exit code 130).
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

inline void report_progress(const StageProgress& progress, std::size_t done, std::size_t total) {
  if (progress) progress(done, total);
}

}  // namespace aisketch
