#include "robot/gcode_precheck.hpp"

#include <algorithm>

#include "robot/firmware_interpreter.hpp"

namespace aisketch {

std::string GcodeRefusal::describe(const GcodeProgram& program) const {
  const std::string line = index < program.lines.size() ? program.lines[index] : std::string();
  return "line " + std::to_string(index + 1) + " ('" + line + "'): " + (code == "length" ? "" : code + " ") + why;
}

std::optional<GcodeRefusal> precheck_program(const GcodeProgram& program, const RobotProfile& profile) {
  FirmwareInterpreter board(profile, profile.home_mm);
  for (std::size_t i = 0; i < program.lines.size(); ++i) {
    const std::string& line = program.lines[i];
    const std::size_t chars = std::size_t(std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; }));
    if (line.size() + 1 > std::size_t(FirmwareLimits::kLineBuffer))
      return GcodeRefusal{i, "length", "longer than the firmware's " + std::to_string(FirmwareLimits::kLineBuffer) + "-byte line buffer"};
    // As the emulator counts it (robot/firmware_emulator.hpp): without spaces, "#n" included.
    if (chars > std::size_t(FirmwareLimits::kCommandSlot))
      return GcodeRefusal{i, "length", "longer than the firmware's " + std::to_string(FirmwareLimits::kCommandSlot) + "-character command slot"};
    const FirmwareLine fl = board.interpret(line, int(i + 1));
    if (fl.error) return GcodeRefusal{i, fl.error->code, fl.error->why};
  }
  return std::nullopt;
}

}  // namespace aisketch
