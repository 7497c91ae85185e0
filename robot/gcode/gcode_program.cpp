#include "robot/gcode/gcode_program.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_parser.hpp"

namespace aisketch {

namespace {

// The words of a line without its comments.
std::vector<std::string> command_words(const std::string& raw) {
  std::istringstream in(strip_gcode_comments(raw));
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

GcodeProgram GcodeProgram::parse(const std::string& text, const RobotProfile& profile) {
  GcodeProgram p;
  const std::vector<GcodeCommand> cmds = parse_gcode(text);
  std::istringstream in(text);
  std::vector<std::string> raw;
  for (std::string line; std::getline(in, line);) raw.push_back(line);
  // The board's time line: when it takes each line and when each motion has run (with its CPU).
  std::map<int, double> line_seconds;
  std::vector<double> ready;
  try {
    FirmwareModel board;
    board.cpu = FirmwareCpu::avr();
    const FirmwareEstimate est = estimate_firmware_time(text, profile, board);
    for (std::size_t k = 0; k < est.line_no.size(); ++k) line_seconds[est.line_no[k]] = est.line_s[k];
    ready = est.ready_s;
  } catch (const std::invalid_argument&) {
  }
  double done = 0.0;
  Vec3 at = profile.home_mm;
  for (const GcodeCommand& c : cmds) {
    // The file's own "#n" (repeated, missing or going backwards where drawings were joined by hand)
    // gives way to the stream's own numbering: replies are matched to lines by it.
    const int id = int(p.lines.size()) + 1;
    std::string line(1, '#');
    line += std::to_string(id);
    for (const std::string& word : command_words(raw[std::size_t(c.line_no - 1)]))
      if (word[0] != '#') line += " " + word;
    const bool motion = c.code == "G0" || c.code == "G1";
    if (motion) {
      if (c.has('X')) at.x() = c.words.at('X');
      if (c.has('Y')) at.y() = c.words.at('Y');
      if (c.has('Z')) at.z() = c.words.at('Z');
    }
    p.lines.push_back(line);
    p.ids.push_back(id);
    p.motion.push_back(motion);
    p.target.push_back(at);
    p.seconds.push_back(line_seconds.count(c.line_no) ? line_seconds[c.line_no] : 0.0);
    done += p.seconds.back();
    p.done_s.push_back(done);
    p.ready_s.push_back(std::size_t(c.line_no) <= ready.size() ? ready[std::size_t(c.line_no - 1)]
                                                               : (p.ready_s.empty() ? 0.0 : p.ready_s.back()));
  }
  return p;
}

}  // namespace aisketch
