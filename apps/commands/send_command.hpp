// `aisketch send FILE.gcode --port /dev/ttyACM0|emulator`: streams a drawing to the arm with a progress
// bar; Ctrl-C lifts the pen and goes home; a lost connection is retried from the last acknowledged line.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_send_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
