#include "robot/motion/safety_check.hpp"

#include <cmath>
#include <sstream>

#include "kinematics/arm_collision.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware/firmware_setup.hpp"

namespace aisketch {

std::string SafetyViolation::describe() const {
  static const char* names[] = {"base", "lower arm", "upper arm"};
  std::ostringstream os;
  os << what << " at t=" << t << " s";
  if (joint >= 0) os << " (" << names[joint] << ")";
  if (what.rfind("collision", 0) != 0) os << ": " << value << " against " << limit;
  return os.str();
}

SafetyReport check_trajectory_safety(const Trajectory& traj, const RobotProfile& p, const SafetyOptions& o) {
  SafetyReport r;
  const UarmKinematics kin(p);
  const double tol = o.tolerance;
  const ArmCollisionChecker collision(p);
  const bool obstacles = collision.has_obstacles();
  auto flag = [&](double t, const std::string& what, int joint, double value, double limit) {
    ++r.violations;
    if (r.first.size() < o.keep) r.first.push_back({t, what, joint, value, limit});
  };
  const auto& S = traj.samples;
  auto above_paper = [&](const Vec3& x) { return x.z() - p.paper.z_at(x.x(), x.y()); };
  auto joints_at = [&](const Vec3& x, double t) {
    JointAngles q;
    const LimitViolation v = kin.solve(x, q);
    if (v != LimitViolation::None)
      flag(t, "joint limit", -1, 0, 0);
    else if (obstacles) {
      if (const auto hit = collision.check(q)) flag(t, "collision: " + hit->describe(), -1, 0, 0);
    }
    return q;
  };
  // Positions at the check rate.
  for (std::size_t i = 0; i < S.size(); ++i) {
    if (i % 4096 == 0) report_progress(o.progress, i, S.size());
    if (i == 0) {
      joints_at(S[0].tool_mm, S[0].t);
      ++r.points_checked;
      continue;
    }
    const TrajectorySample &a = S[i - 1], &b = S[i];
    const double dt = b.t - a.t;
    const int n = std::max(1, int(std::ceil(dt * o.rate_hz)));
    const bool down = a.pen_down && b.pen_down;
    const bool sideways = (b.tool_mm.head<2>() - a.tool_mm.head<2>()).norm() > std::max(1e-9, o.position_tolerance_mm);
    for (int k = 1; k <= n; ++k) {
      const double f = double(k) / n;
      const Vec3 x = a.tool_mm + (b.tool_mm - a.tool_mm) * f;
      const double t = a.t + dt * f;
      joints_at(x, t);
      ++r.points_checked;
      if (down) {
        const bool inside = x.x() >= p.paper.x_mm[0] - tol && x.x() <= p.paper.x_mm[1] + tol &&
                            x.y() >= p.paper.y_mm[0] - tol && x.y() <= p.paper.y_mm[1] + tol &&
                            std::abs(above_paper(x)) <= o.position_tolerance_mm;
        if (!inside) flag(t, "off paper", -1, x.z(), p.paper.z_at(x.x(), x.y()));
      } else if (sideways && above_paper(x) < p.pen_clearance_mm - o.position_tolerance_mm) {
        flag(t, "pen-up clearance", -1, above_paper(x), p.pen_clearance_mm);
      }
    }
  }
  if (!o.joint_rates) return r;
  // Joint speed on every interval, acceleration between consecutive intervals.
  const double vmax = p.motion.joint_speed_deg_s.value, amax = p.motion.joint_accel_deg_s2.value;
  std::vector<double> prev_w(3, 0.0);
  double prev_dt = 0;
  for (std::size_t i = 1; i < S.size(); ++i) {
    const double dt = S[i].t - S[i - 1].t;
    if (dt <= 0) {
      flag(S[i].t, "time not increasing", -1, dt, 0);
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      const double w = (S[i].joints_deg[std::size_t(j)] - S[i - 1].joints_deg[std::size_t(j)]) / dt;
      if (std::abs(w) > vmax * (1 + tol)) flag(S[i].t, "joint speed", j, std::abs(w), vmax);
      if (i > 1) {
        const double acc = std::abs(w - prev_w[std::size_t(j)]) / (0.5 * (dt + prev_dt));
        if (acc > amax * (1 + tol)) flag(S[i].t, "joint acceleration", j, acc, amax);
      }
      prev_w[std::size_t(j)] = w;
    }
    prev_dt = dt;
  }
  return r;
}

SafetyOptions arm_motion_safety_options() {
  SafetyOptions o;
  o.joint_rates = false;
  o.position_tolerance_mm = FirmwareSetup::kOnPaperMm;
  return o;
}

nlohmann::json safety_report_json(const SafetyReport& r) {
  nlohmann::json j = {{"ok", r.ok()}, {"points_checked", r.points_checked}, {"violations", r.violations}};
  if (!r.first.empty()) {
    const SafetyViolation& v = r.first.front();
    j["first"] = {{"t_s", v.t},       {"what", v.what},   {"joint", v.joint},
                  {"value", v.value}, {"limit", v.limit}, {"text", v.describe()}};
  }
  return j;
}

}  // namespace aisketch
