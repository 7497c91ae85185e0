// What both trainers' loops share: the per-step time average behind the ETA, whether to stop (asked
// for, or the run's time budget spent), and the means of the loss columns since the last log row.
#pragma once

#include <chrono>
#include <functional>
#include <vector>

namespace aisketch {

class TrainingPace {
 public:
  TrainingPace(double max_minutes, std::function<bool()> stop_requested)
      : max_minutes_(max_minutes), stop_requested_(std::move(stop_requested)) {}
  void start_step() { step_started_ = Clock::now(); }
  void end_step() {
    const double dt = std::chrono::duration<double>(Clock::now() - step_started_).count();
    seconds_per_step_ = seconds_per_step_ == 0 ? dt : 0.95 * seconds_per_step_ + 0.05 * dt;
  }
  double seconds_per_step() const { return seconds_per_step_; }
  double eta_s(int steps_left) const { return seconds_per_step_ * steps_left; }
  bool should_stop() const {
    const double minutes = std::chrono::duration<double>(Clock::now() - started_).count() / 60.0;
    return (stop_requested_ && stop_requested_()) || (max_minutes_ > 0 && minutes >= max_minutes_);
  }

 private:
  using Clock = std::chrono::steady_clock;
  double max_minutes_;
  std::function<bool()> stop_requested_;
  Clock::time_point started_ = Clock::now(), step_started_ = started_;
  double seconds_per_step_ = 0;
};

class LossWindow {
 public:
  void add(const std::vector<double>& values) {
    if (sums_.empty()) sums_.assign(values.size(), 0.0);
    for (std::size_t i = 0; i < values.size(); ++i) sums_[i] += values[i];
    ++count_;
  }
  // The means since the last take, and a fresh window.
  std::vector<double> take() {
    std::vector<double> means = sums_;
    for (double& m : means) m /= count_;
    sums_.clear(), count_ = 0;
    return means;
  }

 private:
  std::vector<double> sums_;
  int count_ = 0;
};

}  // namespace aisketch
