// The uArm Swift Pro 4.10 board's fixed numbers that every model of it (the profile's check, the
// writer, interpreter, Grbl planner, time estimator, bound, pen-up cost, emulator) must share: the
// joint step scale, the feed ceiling, the fresh board's junction deviation and G0 acceleration, and the
// documented M204 range. Here, below the profile, so that a firmware 4.x profile that contradicts
// them is refused when it is read (kinematics/robot_profile.cpp). Units: the firmware's joint unit is
// 80° (6400 steps); feeds are units/min; accelerations units/s².
#pragma once

namespace aisketch::firmware {

constexpr double kStepsPerDeg = 80.0;                         // steps of each joint's motor per degree
constexpr double kDegPerUnit = 80.0;                          // one Grbl unit of a joint axis
constexpr double kStepsPerUnit = kStepsPerDeg * kDegPerUnit;  // $100–$102
constexpr double kMaxFeed = 100.0;                            // units/min: F is capped here (G0 and G1)
constexpr double kJunctionDeviation = 0.01;                   // units, $11 on a fresh board
constexpr double kG1BaseAccelCap = 1.3;                       // units/s²: a G1's base joint accelerates at most this
constexpr double kFreshBoardG0Accel = 10.0;                   // units/s²: $120–$122 of a board never saved
constexpr double kDocumentedMaxG0Accel = 5.0;                 // protocol V4.2.0, M204: "A=0~5"

// A G1's acceleration at feed F (units/min, already capped at kMaxFeed): every joint's, in units/s²,
// the base's at most kG1BaseAccelCap.
constexpr double g1_accel(double feed) { return 0.5 + feed * 4.5 / 100.0; }

}  // namespace aisketch::firmware
