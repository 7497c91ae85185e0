#include "robot/firmware/arm_motion.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_interpreter.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/grbl_planner.hpp"

namespace aisketch {

namespace {

class Sampler {
 public:
  Sampler(const RobotProfile& profile, const FirmwareModel& model)
      : cell_(profile), interpreter_(profile, model.start_mm.value_or(profile.home_mm)) {}

  void add(double t, const std::array<double, 3>& steps, bool waypoint) {
    TrajectorySample s;
    s.t = t;
    const JointAngles q = interpreter_.joints_at(steps);
    s.joints_deg = {q.base, q.lower, q.upper};
    s.tool_mm = interpreter_.tool_at(steps);
    s.pen_down = std::abs(cell_.height_above_paper(s.tool_mm)) <= FirmwareSetup::kOnPaperMm;
    s.waypoint = waypoint;
    if (!out_.samples.empty()) {
      const TrajectorySample& a = out_.samples.back();
      const double dz = cell_.height_above_paper(s.tool_mm) - cell_.height_above_paper(a.tool_mm);
      if (a.pen_down && s.pen_down)
        s.phase = MotionPhase::Draw;
      else if ((s.tool_mm.head<2>() - a.tool_mm.head<2>()).norm() < std::abs(dz))
        s.phase = dz > 0 ? MotionPhase::Lift : MotionPhase::Drop;
      else
        s.phase = MotionPhase::Travel;
    }
    out_.samples.push_back(s);
  }
  Trajectory take() { return std::move(out_); }

 private:
  Workcell cell_;
  FirmwareInterpreter interpreter_;
  Trajectory out_;
};

std::array<double, 3> steps_between(const RunBlock& b, double f) {
  std::array<double, 3> s{};
  for (std::size_t j = 0; j < 3; ++j) s[j] = b.from_steps[j] + f * double(b.to_steps[j] - b.from_steps[j]);
  return s;
}

}  // namespace

Trajectory sample_arm_motion(const FirmwareEstimate& est, const RobotProfile& profile, const FirmwareModel& model,
                             double period_s) {
  if (!(period_s > 0)) throw std::invalid_argument("arm motion: the sample period must be positive");
  Sampler sampler(profile, model);
  const auto& blocks = est.blocks_run;
  const std::array<double, 3> origin{0, 0, 0};
  std::array<double, 3> at = blocks.empty() ? origin : steps_between(blocks.front(), 0.0);
  sampler.add(0.0, at, false);
  double t = 0.0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const RunBlock& b = blocks[i];
    if (b.start_s > t + 1e-9) sampler.add(b.start_s, at, false);  // the arm stands, waiting
    const GrblRamp ramp = grbl_block_ramp(b.length, b.entry_sqr, b.exit, b.nominal_sqr, b.accel);
    const int n = std::max(1, int(std::ceil(b.seconds / period_s - 1e-9)));
    for (int k = 1; k <= n; ++k) {
      const double tau = b.seconds * double(k) / n;
      const double f = k == n ? 1.0 : std::clamp(ramp.distance_at(tau / 60.0) / b.length, 0.0, 1.0);
      const bool line_end = k == n && (i + 1 == blocks.size() || blocks[i + 1].line_no != b.line_no);
      sampler.add(b.start_s + tau, steps_between(b, f), line_end);
    }
    at = steps_between(b, 1.0);
    t = b.start_s + b.seconds;
  }
  if (est.total_s > t + 1e-9) sampler.add(est.total_s, at, false);
  return sampler.take();
}

ArmMotion arm_motion(const std::string& gcode, const RobotProfile& profile, double period_s) {
  FirmwareModel model;
  model.cpu = FirmwareCpu::avr();
  model.record_blocks = true;
  ArmMotion m;
  m.estimate = estimate_firmware_time(gcode, profile, model);
  m.trajectory = sample_arm_motion(m.estimate, profile, model, period_s);
  return m;
}

}  // namespace aisketch
