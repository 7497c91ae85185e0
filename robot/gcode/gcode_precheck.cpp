#include "robot/gcode/gcode_precheck.hpp"

#include <algorithm>

#include "robot/firmware/firmware_interpreter.hpp"
#include "robot/gcode/gcode_parser.hpp"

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
      return GcodeRefusal{
          i, "length",
          "longer than the firmware's " + std::to_string(FirmwareLimits::kLineBuffer) + "-byte line buffer"};
    // As the emulator counts it (robot/firmware/firmware_emulator.hpp): without spaces, "#n" included.
    if (chars > std::size_t(FirmwareLimits::kCommandSlot))
      return GcodeRefusal{
          i, "length",
          "longer than the firmware's " + std::to_string(FirmwareLimits::kCommandSlot) + "-character command slot"};
    const FirmwareLine fl = board.interpret(line, int(i + 1));
    if (fl.error) return GcodeRefusal{i, fl.error->code, fl.error->why};
  }
  return std::nullopt;
}

std::size_t count_firmware_pieces(const std::string& text, const Vec3& start_mm) {
  std::size_t pieces = 0;
  Vec3 at = start_mm;
  double feed = 0.0;
  bool relative = false, inches = false;
  for (const GcodeCommand& c : parse_gcode(text)) {
    if (c.code == "G90")
      relative = false;
    else if (c.code == "G91")
      relative = true;
    else if (c.code == "G20")
      inches = true;
    else if (c.code == "G21")
      inches = false;
    if (c.code != "G0" && c.code != "G1") continue;
    const double unit = inches ? 25.4 : 1.0;
    if (c.has('F')) feed = c.words.at('F') * unit;
    Vec3 to = at;
    for (int k = 0; k < 3; ++k) {
      const char axis = "XYZ"[k];
      if (c.has(axis)) to[k] = (relative ? at[k] : 0.0) + c.words.at(axis) * unit;
    }
    pieces += c.code == "G0" ? 1 : firmware_g1_pieces((to - at).norm(), feed);
    at = to;
  }
  return pieces;
}

}  // namespace aisketch
