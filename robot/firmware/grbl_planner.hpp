// The look-ahead planner of firmware 4.10 (Grbl 0.9j underneath), as a model that times blocks instead of
// stepping them: an 18-slot ring that holds at most 17 blocks, junction speeds from the junction
// deviation, a reverse and a forward pass after every added block (with Grbl's "planned" pointer, so
// blocks the planner considers final are never revisited), and the oldest block executed only when the
// ring is full, on the plan it has at that moment. Blocks are in joint space: 1 unit = 6400 steps = 80°,
// per-axis speed and acceleration caps, speeds in units/min and accelerations in units/min² as the
// firmware holds them. Block times come from the stepper's ramp classification (trapezoid, triangle,
// acceleration or deceleration only), integrated exactly.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "kinematics/firmware_constants.hpp"

namespace aisketch {

struct GrblBlock {
  double length = 0;     // units (Euclidean over the three joints)
  double entry_sqr = 0;  // (units/min)²
  double max_entry_sqr = 0;
  double max_junction_sqr = 0;
  double nominal_sqr = 0;
  double accel = 0;  // units/min²
  std::uint32_t step_events = 0;
  int tag = 0;         // caller's tag (the file line)
  double tool_mm = 0;  // caller's: the tool's Cartesian travel over the block
  std::array<std::int32_t, 3> from_steps{0, 0, 0}, to_steps{0, 0, 0};  // where the axes stand before and after
};

// One block as the stepper runs it: the time, and the top speed reached (units/min).
struct ExecutedBlock {
  GrblBlock block;
  double exit_speed = 0;  // units/min
  double seconds = 0;
  double top_speed = 0;
};

// Grbl's limit on the speed² through a junction whose blocks' unit directions meet at cos_theta =
// −in·out (1: a full reversal, −1: straight on), for the block after it accelerating at `accel`
// (units/min²) and junction deviation `deviation` (units); (units/min)².
double grbl_junction_sqr(double cos_theta, double accel, double deviation);

// How the stepper runs a block of length L (units), entry speed² v0sq, planned exit speed v1, nominal
// speed² vnsq and acceleration a (units/min, units/min²), as Grbl's ramp classification has it
// (trapezoid, triangle, acceleration or deceleration only): distances of each ramp, the top speed and
// the speed it really leaves at (acceleration or deceleration only: not v1).
struct GrblRamp {
  double v0 = 0, v_top = 0, v_end = 0, accel = 0;
  double d_acc = 0, d_cruise = 0, d_dec = 0;
  double minutes() const;
  double distance_at(double t_min) const;  // units covered after t_min minutes, capped at the block's length
};
GrblRamp grbl_block_ramp(double L, double v0sq, double v1, double vnsq, double a);

// The time in minutes of such a block; vtop receives the top speed reached.
double grbl_block_minutes(double L, double v0sq, double v1, double vnsq, double a, double& vtop);

class GrblPlanner {
 public:
  static constexpr int kSlots = 18;  // BLOCK_BUFFER_SIZE of the Swift Pro build; one slot stays empty

  struct Settings {
    double junction_deviation = firmware::kJunctionDeviation;  // units ($11)
    std::array<double, 3> max_rate{1e5, 1e5, 1e5};             // units/min per axis ($110–$112)
    double steps_per_unit = firmware::kStepsPerUnit;           // $100–$102
  };

  explicit GrblPlanner(Settings settings, std::function<void(const ExecutedBlock&)> on_executed);

  // Adds the move to the absolute step target at feed (units/min; negative: the axes' max rate) with
  // the given per-axis accelerations (units/min²). Returns false when the move has no steps (dropped).
  // The caller makes room first with execute_oldest() when full().
  bool add(const std::array<std::int32_t, 3>& target_steps, double feed, const std::array<double, 3>& axis_accel,
           int tag, double tool_mm = 0);

  // Where the axes stand (absolute steps); only while no block is queued.
  void set_position(const std::array<std::int32_t, 3>& steps) { position_ = steps; }
  bool full() const { return tail_ == next_head_; }
  bool empty() const { return head_ == tail_; }
  int count() const { return (head_ - tail_ + kSlots) % kSlots; }
  // Runs the oldest block on the current plan and discards it; false when empty.
  bool execute_oldest();
  void drain() {
    while (execute_oldest()) {
    }
  }
  // "$11=": applies to blocks added from now on.
  void set_junction_deviation(double units) { settings_.junction_deviation = units; }

 private:
  static int next(int i) { return (i + 1) % kSlots; }
  static int prev(int i) { return (i + kSlots - 1) % kSlots; }
  void recalculate();

  Settings settings_;
  std::function<void(const ExecutedBlock&)> on_executed_;
  std::array<GrblBlock, kSlots> ring_{};
  int tail_ = 0, head_ = 0, next_head_ = 1, planned_ = 0;
  std::array<std::int32_t, 3> position_{0, 0, 0};
  std::array<double, 3> previous_unit_{0, 0, 0};
  double previous_nominal_sqr_ = 0;
};

}  // namespace aisketch
