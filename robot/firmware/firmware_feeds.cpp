#include "robot/firmware/firmware_feeds.hpp"

#include <algorithm>
#include <cmath>

#include "core/segment_douglas_peucker.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"

namespace aisketch {

std::vector<FirmwareMove> firmware_moves(const Trajectory& trajectory, double tolerance_mm) {
  std::vector<Vec3> pts;
  std::vector<bool> draw;
  for (const TrajectorySample& s : trajectory.samples) {
    if (!s.waypoint) continue;
    pts.push_back(s.tool_mm);
    draw.push_back(s.phase == MotionPhase::Draw);
  }
  std::vector<bool> keep(pts.size(), false);
  // Runs of moves of one kind (drawing or not) share their end points; each run is simplified alone.
  std::size_t start = 0;
  for (std::size_t i = 1; i <= pts.size(); ++i) {
    if (i < pts.size() && (i == 1 || draw[i] == draw[i - 1])) continue;
    keep[start] = true;
    keep[i - 1] = true;
    if (i - 1 > start)
      mark_douglas_peucker(
          pts, start, i - 1, [&](std::size_t, std::size_t) { return tolerance_mm; }, keep);
    start = i - 1;
  }
  std::vector<FirmwareMove> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!keep[i]) continue;
    if (!out.empty() && (out.back().to - pts[i]).norm() < 1e-9) continue;
    out.push_back({pts[i], i > 0 && draw[i], 0.0});
  }
  return out;
}

FeedTuning tune_feeds(std::vector<FirmwareMove>& moves, const RobotProfile& profile,
                      const std::function<std::string(const std::vector<FirmwareMove>&)>& render) {
  const UarmKinematics arm(profile);
  const FirmwareSetup fw = firmware_setup(profile);
  const double max_f = fw.max_feed, unit = fw.joint_unit_deg;
  const double draw_cap = fw.draw_speed_mm_s, travel_cap = fw.travel_speed_mm_s;
  auto cap_of = [&](const FirmwareMove& m) { return m.draw ? draw_cap : travel_cap; };
  // Start from the F whose joint speed gives the cap along the whole move's joint path; never go below
  // half of it (the model's top speeds are not exact to the step, and a lower F is only slower).
  Vec3 from = profile.home_mm;
  std::vector<double> floor_f(moves.size(), 0.01);
  for (std::size_t i = 0; i < moves.size(); ++i) {
    FirmwareMove& m = moves[i];
    JointAngles a, b;
    const double d = (m.to - from).norm();
    m.feed = max_f;
    if (d > 1e-6 && arm.solve(from, a) == LimitViolation::None && arm.solve(m.to, b) == LimitViolation::None) {
      const double joint_units =
          std::sqrt(std::pow(b.base - a.base, 2) + std::pow(b.lower - a.lower, 2) + std::pow(b.upper - a.upper, 2)) /
          unit;
      m.feed = std::clamp(cap_of(m) * joint_units / d * 60.0, 1.0, max_f);
    }
    floor_f[i] = 0.5 * m.feed;
    from = m.to;
  }
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  FeedTuning best;
  std::vector<FirmwareMove> best_moves;
  // Rounds that raise F under the caps and lower it over them, then rounds that only lower it where a
  // line is over its cap (a lower F is never faster anywhere), until the file is within every cap.
  constexpr int kRaiseRounds = 8, kRepairRounds = 12;
  constexpr double kAim =
      0.995;  // aim just under each cap: neighbours' changes move a line's top speed too, and the repair rounds catch those
  for (int round = 0; round < kRaiseRounds + kRepairRounds; ++round) {
    const FirmwareEstimate est = estimate_firmware_time(render(moves), profile, board);
    if (est.line_peak_mm_s.size() != moves.size() || !est.errors.empty())
      break;  // the model cannot run it as written: keep what we had
    double worst = 0;
    for (std::size_t i = 0; i < moves.size(); ++i) worst = std::max(worst, est.line_peak_mm_s[i] / cap_of(moves[i]));
    ++best.rounds;
    const bool within = worst <= 1.0;
    if (within && (best_moves.empty() || est.total_s < best.firmware_s)) {
      best_moves = moves;
      best.firmware_s = est.total_s;
      best.worst_ratio = worst;
    }
    const bool raising = round < kRaiseRounds;
    if (!raising && within) break;
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const double peak = est.line_peak_mm_s[i], cap = cap_of(moves[i]);
      const double ratio = peak > 1e-9 ? kAim * cap / peak : 2.0;
      // While raising, never below the floor (a top speed read from a few truncated steps can be off).
      // Repairing, as low as it takes, and below the top speed the joints reached (a line that never
      // reaches its F, short or still accelerating, does not slow for a lower F above that speed): a
      // lower F is never faster anywhere, so the repair converges.
      if (peak > cap && raising)
        moves[i].feed = std::max(floor_f[i], moves[i].feed * std::max(0.3, ratio));
      else if (peak > cap)
        moves[i].feed = std::max(0.01, std::min(moves[i].feed, est.line_peak_feed[i]) * std::max(0.3, ratio));
      else if (raising)
        moves[i].feed = std::min(max_f, moves[i].feed * std::min(1.6, ratio));
    }
  }
  if (!best_moves.empty()) moves = best_moves;
  return best;
}

}  // namespace aisketch
