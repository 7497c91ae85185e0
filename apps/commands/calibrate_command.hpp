// `aisketch calibrate --port /dev/ttyACM0|emulator -o my_arm.json`: measures the user's own arm, pen and
// paper and writes their profile (never a shipped one):
//   1. paper plane: the motors let go (M2019), the user guides the pen onto 3 or 4 spots of the paper,
//      each read from the joint encoders (P2220); a plane is fitted, drawings then follow it in z, and
//      the pen-up clearance is the fit's residual plus a margin; the motors lock again (M17);
//   2. test card: lines and circles at rising drawing speeds and G0 accelerations (within the
//      documented A = 0~5), one row each, drawn once; the user names the fastest clean row, which sets
//      the profile's drawing speed and G0 acceleration;
//   3. that acceleration is saved on the board once (M204 A) and the profile records that the board
//      holds it, so drawings save no setting at all.
// `plan`, `draw`, `send`, `serve` and `terminal` take the written profile with --robot.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_calibrate_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
