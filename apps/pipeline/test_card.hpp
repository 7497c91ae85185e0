// The calibration test card: one row per (drawing speed, G0 acceleration) pair, each a straight line,
// a large and a small circle drawn at that row's settings, rows from the slowest (the paper's far edge)
// to the fastest. The user picks the fastest row whose lines came out clean; that row's settings go
// into their own profile. Speeds in tool mm/s, accelerations in firmware units (80°) per s², never past
// the documented A = 0~5. Each row saves its acceleration once (`M204 A`), so the card saves at most one
// setting per row: once in the arm's life, not per drawing.
#pragma once

#include <string>
#include <vector>

#include "core/stroke.hpp"
#include "kinematics/robot_profile.hpp"

namespace aisketch {

struct TestCardRow {
  double draw_speed_mm_s = 0.0;
  double g0_accel = 0.0;
};

// 20–100 mm/s against A 1.3–5, in `count` (2–8) steps.
std::vector<TestCardRow> test_card_rows(int count = 5);

// Row `row` of `rows` on the paper: paper millimetres (u right, v down), inside the profile's paper.
std::vector<Stroke> test_card_row_strokes(const RobotProfile& profile, int row, int rows);

// The profile a row is drawn with: its speed and acceleration, and the board holding board_g0_accel.
RobotProfile test_card_row_profile(const RobotProfile& profile, const TestCardRow& row, double board_g0_accel);

// The whole card as one firmware 4.x G-code file, planned row by row by the plan pipeline.
// Throws std::invalid_argument for profiles other than firmware 4.x.
// board_after, when given, receives the G0 acceleration the board holds once the card has run.
std::string test_card_gcode(const RobotProfile& profile, const std::vector<TestCardRow>& rows,
                            double* board_after = nullptr);

}  // namespace aisketch
