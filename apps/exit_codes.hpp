// Exit codes shared by every aisketch command.
#pragma once

namespace aisketch::exit_code {
constexpr int ok = 0;
constexpr int failure = 1;       // an internal error
constexpr int bad_input = 2;     // unusable input, configuration or output folder
constexpr int outside_limits = 3;  // the plan leaves the robot's reach or joint limits: no G-code written
}  // namespace aisketch::exit_code
