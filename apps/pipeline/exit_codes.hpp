// Exit codes shared by every aisketch command.
#pragma once

namespace aisketch::exit_code {
constexpr int ok = 0;
constexpr int failure = 1;         // an internal error
constexpr int bad_input = 2;       // unusable input, configuration or output folder
constexpr int outside_limits = 3;  // past a stated input limit (core/input_limits.hpp), the robot's reach or
                                   // joint limits, or refused by the arm: no G-code written or sent
constexpr int interrupted = 130;   // stopped by Ctrl-C or SIGTERM before finishing: nothing committed
}  // namespace aisketch::exit_code
