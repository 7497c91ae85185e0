// What a pen-up move between two drawn points costs on firmware 4.10, as the 4.x writer writes it
// (robot/gcode/uarm_gcode.hpp with robot/gcode/pen_up_heights.hpp): a G0 up to the clearance height, a G0 across
// and a G0 down, each one joint-space block at the drawing's G0 acceleration (robot/firmware/firmware_setup.hpp), timed by
// the firmware's own planner (robot/firmware/grbl_planner.hpp: junction speeds between the three, at rest
// before and after). The hop's F is 100, the firmware's ceiling, unless the tool would then pass the
// profile's travel speed on average, as robot/firmware/firmware_feeds.hpp tunes it. This is the ordering's cost
// for firmware 4.x profiles: the planner's own pen-up model (solvers/move_cost.hpp) lifts the pen
// further and times a Cartesian motion the board does not run, and costs every hop shorter than about
// 9 mm the same, where the board's time still grows with the hop.
// Left out, being the same for every order: the board's CPU for the five lines of a move (a hop
// never waits on it) and the drawing's one M204 line. Left out as rare: hops that bow too much for a G0 and cross
// as a G1. Seconds; points in paper millimetres.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

class FirmwarePenUpCost final : public MoveCost {
 public:
  // A move's end: the joints at clearance (whole steps, as the board counts them, in units of 80°)
  // and the G0 block between there and the paper.
  struct End {
    bool reachable = false;
    std::array<std::int32_t, 3> raised_steps{0, 0, 0};
    Vec3 raised{0, 0, 0};  // units
    Vec3 up{0, 0, 0};      // unit vector of the lift in joint space
    double length = 0;     // units; 0 where the lift has no whole step
    double accel = 0;      // units/min²
  };

  // Whether the cost describes the profile's pen-up moves: firmware 4.x G-code, and no obstacles
  // (those moves are routed around them, and written as planned).
  static bool applies_to(const RobotProfile& profile) {
    return profile.gcode.dialect == GcodeDialect::UarmSwiftPro4 && profile.obstacles.empty();
  }

  // How a move meets what comes before and after it, for the time bound (robot/firmware/firmware_time_bound.hpp);
  // the ordering leaves it. entry_sqr, exit_sqr: the highest speed² (units/min)² the board can carry
  // into the lift and out of the drop (0: from and to a stop). ceiling_feed: the hop at the F ceiling
  // instead of the writer's feed, and each junction at the larger of its blocks' accelerations.
  // cap_mm_s > 0: no block faster than its tool travel at this speed (the lift and drop travel the
  // clearance, the hop at least the two points' distance on the paper).
  struct Boundary {
    double entry_sqr = 0, exit_sqr = 0;
    bool ceiling_feed = false;
    double cap_mm_s = 0;
  };

  explicit FirmwarePenUpCost(const RobotProfile& profile);
  // With another G0 acceleration than the profile's (units/s²).
  FirmwarePenUpCost(const RobotProfile& profile, double g0_accel);
  double operator()(const Vec2& a, const Vec2& b) const override;
  double lower_bound(double distance_mm) const override;
  std::unique_ptr<MoveCost> prepared(const std::vector<Vec2>& points) const override;
  End end(const Vec2& p) const;
  // operator() from the two ends (0 where either is out of reach: the limit check reports those).
  double between(const Vec2& a, const End& ea, const Vec2& b, const End& eb) const;
  // The lift at a, the hop and the drop at b in that direction, meeting its neighbours as edge says.
  double between(const Vec2& a, const End& ea, const Vec2& b, const End& eb, const Boundary& edge) const;
  // An end standing at a robot-frame pose with no lift (home): the move from it is a hop and a drop.
  End resting_at(const Vec3& robot_mm) const;

 private:
  Workcell cell_;
  UarmKinematics kin_;
  FirmwareSetup fw_;           // the drawing's, g0_accel as asked (units/s², every axis's cap for a G0)
  double min_lift_units_ = 0;  // the shortest lift to clearance anywhere on the paper (joint units)
  double mm_per_unit_ = 1e9;   // the most the tool moves per joint unit anywhere on the paper
};

}  // namespace aisketch
