// Pen-down segments, rounded to 0.01 mm, of what a G-code program plans and of what the emulated arm
// executed: equal sets with equal counts mean nothing was drawn twice or skipped.
#pragma once

#include <cmath>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "robot/firmware/firmware_emulator.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch::testing {

using Segment = std::tuple<long, long, long, long>;
using Moves = std::vector<std::pair<Vec3, Vec3>>;

inline long centi_mm(double v) { return long(std::lround(v * 100)); }

inline std::multiset<Segment> pen_down(const Moves& moves, double paper_z) {
  std::multiset<Segment> out;
  for (const auto& [a, b] : moves) {
    if (std::abs(a.z() - paper_z) < 1e-3 && std::abs(b.z() - paper_z) < 1e-3 && (a - b).norm() > 1e-6) {
      out.insert({centi_mm(a.x()), centi_mm(a.y()), centi_mm(b.x()), centi_mm(b.y())});
    }
  }
  return out;
}

inline Moves planned_moves(const GcodeProgram& p, const RobotProfile& profile) {
  Moves moves;
  Vec3 at = profile.home_mm;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    if (!p.motion[i]) continue;
    moves.emplace_back(at, p.target[i]);
    at = p.target[i];
  }
  return moves;
}

inline Moves executed_moves(const FirmwareEmulator& emu) {
  Moves moves;
  for (const auto& m : emu.executed()) moves.emplace_back(m.from, m.to);
  return moves;
}

}  // namespace aisketch::testing
