// A timed trajectory: what the arm does at each instant, as written to trajectory.json and G-code.
#pragma once

#include <array>
#include <vector>

#include "core/geometry.hpp"
#include "core/path_tolerance.hpp"

namespace aisketch {

enum class MotionPhase { Draw, Travel, Lift, Drop };

struct TrajectorySample {
  double t = 0.0;                      // seconds from the start
  std::array<double, 3> joints_deg{};  // base, lower arm (θa), upper arm (θb)
  Vec3 tool_mm{0.0, 0.0, 0.0};         // pen tip in the robot frame
  bool pen_down = false;
  MotionPhase phase = MotionPhase::Travel;  // the motion that leads from the previous sample to this one
  bool waypoint = false;                    // ends one straight motion segment (one G-code line)
};

struct PhaseTimes {
  double draw = 0.0, travel = 0.0, lift = 0.0;  // lift counts both raising and lowering the pen
  double total() const { return draw + travel + lift; }
};

struct Trajectory {
  std::vector<TrajectorySample> samples;
  // How far the drawn path may stray from the plan's strokes (mm): the timing's corner blending took
  // its share of it, and a G-code writer may take its own (core/path_tolerance.hpp).
  double path_tolerance_mm = kDefaultPathToleranceMm;

  double duration() const { return samples.empty() ? 0.0 : samples.back().t - samples.front().t; }

  // Time summed over the samples themselves, so reported times are those of what was written.
  PhaseTimes phase_times() const {
    PhaseTimes out;
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const double dt = samples[i].t - samples[i - 1].t;
      switch (samples[i].phase) {
        case MotionPhase::Draw: out.draw += dt; break;
        case MotionPhase::Travel: out.travel += dt; break;
        case MotionPhase::Lift:
        case MotionPhase::Drop: out.lift += dt; break;
      }
    }
    return out;
  }
};

}  // namespace aisketch
