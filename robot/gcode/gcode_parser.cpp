#include "robot/gcode/gcode_parser.hpp"

#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kinematics/workcell.hpp"

namespace aisketch {

std::string strip_gcode_comments(const std::string& raw) {
  std::string line;
  int paren = 0;
  for (char c : raw) {
    if (c == ';') break;
    if (c == '(')
      ++paren;
    else if (c == ')')
      paren = std::max(0, paren - 1);
    else if (!paren)
      line += c;
  }
  return line;
}

std::vector<GcodeCommand> parse_gcode(const std::string& text) {
  std::vector<GcodeCommand> out;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    std::istringstream words(strip_gcode_comments(raw));
    std::string w;
    GcodeCommand cmd;
    cmd.line_no = line_no;
    while (words >> w) {
      if (w[0] == '#') {
        const std::string digits = w.substr(1);
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
          throw std::invalid_argument("G-code line " + std::to_string(line_no) + ": malformed line number '" + w + "'");
        cmd.id = std::stoi(digits);
        continue;
      }
      const char letter = char(std::toupper(static_cast<unsigned char>(w[0])));
      std::size_t used = 0;
      double value = 0;
      try {
        value = std::stod(w.substr(1), &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (w.size() < 2 || used != w.size() - 1 || !std::isalpha(static_cast<unsigned char>(w[0]))) {
        throw std::invalid_argument("G-code line " + std::to_string(line_no) + ": malformed word '" + w + "'");
      }
      if (!std::isfinite(value) || std::abs(value) > 1e9)
        throw std::invalid_argument("G-code line " + std::to_string(line_no) + ": word '" + w +
                                    "' is not a finite number");
      if (cmd.code.empty() && (letter == 'G' || letter == 'M'))
        cmd.code = std::string(1, letter).append(w, 1);
      else
        cmd.words[letter] = value;
    }
    if (!cmd.code.empty()) out.push_back(std::move(cmd));
  }
  return out;
}

std::vector<ToolpathPoint> gcode_toolpath(const std::string& text, const RobotProfile& profile) {
  const std::vector<GcodeCommand> cmds = parse_gcode(text);
  std::vector<ToolpathPoint> path;
  if (profile.gcode.dialect == GcodeDialect::Grbl) {
    const Workcell cell(profile);
    double x = 0, y = 0, z = profile.pen_lift_mm, feed = 0;
    bool servo_down = false;
    const bool servo = profile.gcode.pen_command == "m3m5";
    for (const GcodeCommand& c : cmds) {
      const bool move = c.code == "G0" || c.code == "G1";
      if (c.code == "M3")
        servo_down = true;
      else if (c.code == "M5")
        servo_down = false;
      if (!move && c.code != "M3" && c.code != "M5") continue;
      if (c.has('X')) x = c.words.at('X');
      if (c.has('Y')) y = c.words.at('Y');
      if (c.has('Z')) z = c.words.at('Z');
      if (c.has('F')) feed = c.words.at('F');
      const bool down = servo ? servo_down : z <= 1e-6;
      const Vec2 uv(x, cell.paper_height_mm() - y);
      path.push_back(
          {cell.paper_to_robot(uv, down ? 0.0 : profile.pen_lift_mm), down, c.code == "G0", feed, c.line_no});
    }
    return path;
  }
  Vec3 p = profile.home_mm;
  double feed = 0;
  for (const GcodeCommand& c : cmds) {
    if (c.code != "G0" && c.code != "G1") continue;
    if (c.has('X')) p.x() = c.words.at('X');
    if (c.has('Y')) p.y() = c.words.at('Y');
    if (c.has('Z')) p.z() = c.words.at('Z');
    if (c.has('F')) feed = c.words.at('F');
    const bool rapid = c.code == "G0" && profile.gcode.dialect != GcodeDialect::UarmSwiftPro3;
    // Written to 0.01 mm: on a tilted paper the height under the rounded x, y differs by a little more.
    const double tol = profile.paper.tilted() ? 0.02 : 1e-3;
    path.push_back({p, p.z() <= profile.paper.z_at(p.x(), p.y()) + tol, rapid, feed, c.line_no});
  }
  return path;
}

}  // namespace aisketch
