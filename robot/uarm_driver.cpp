#include "robot/uarm_driver.hpp"

#include <chrono>
#include <deque>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware_time_estimator.hpp"
#include "robot/gcode_parser.hpp"
#include "robot/serial_port.hpp"

namespace aisketch {

namespace {

using Clock = std::chrono::steady_clock;

std::string error_meaning(const std::string& code) {
  if (code == "E20") return "command not recognized";
  if (code == "E21") return "bad parameters or line too long";
  if (code == "E22") return "target out of the arm's reach";
  if (code == "E23") return "command buffer full";
  if (code == "E24") return "power lost";
  if (code == "E25") return "operation failed";
  return "firmware error";
}

}  // namespace

GcodeProgram GcodeProgram::parse(const std::string& text, const RobotProfile& profile) {
  GcodeProgram p;
  const std::vector<GcodeCommand> cmds = parse_gcode(text);
  std::istringstream in(text);
  std::vector<std::string> raw;
  for (std::string line; std::getline(in, line);) raw.push_back(line);
  std::map<int, double> line_seconds;  // for the ETA; a file the model cannot run (a target out of reach) streams anyway
  try {
    const FirmwareEstimate est = estimate_firmware_time(text, profile);
    for (std::size_t k = 0; k < est.line_no.size(); ++k) line_seconds[est.line_no[k]] = est.line_s[k];
  } catch (const std::invalid_argument&) {
  }
  Vec3 at = profile.home_mm;
  for (const GcodeCommand& c : cmds) {
    if (c.id < 0) throw std::invalid_argument("G-code line " + std::to_string(c.line_no) + " has no '#n' number (firmware 4.x lines are numbered)");
    std::string line = raw[std::size_t(c.line_no - 1)];
    if (const auto semi = line.find(';'); semi != std::string::npos) line.erase(semi);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    const bool motion = c.code == "G0" || c.code == "G1";
    if (motion) {
      if (c.has('X')) at.x() = c.words.at('X');
      if (c.has('Y')) at.y() = c.words.at('Y');
      if (c.has('Z')) at.z() = c.words.at('Z');
    }
    p.lines.push_back(line);
    p.ids.push_back(c.id);
    p.motion.push_back(motion);
    p.target.push_back(at);
    p.seconds.push_back(line_seconds.count(c.line_no) ? line_seconds[c.line_no] : 0.0);
  }
  return p;
}

struct UarmDriver::Impl {
  SerialPort port;
  RobotProfile profile;
  DriverOptions options;
  int control_id = 900000;
  Impl(const std::string& device, const RobotProfile& p, DriverOptions o) : port(device), profile(p), options(o) {}

  // Sends one control command and waits for its own reply (other lines are ignored).
  std::string command(const std::string& body, double timeout_s) {
    const int id = ++control_id;
    port.write_line("#" + std::to_string(id) + " " + body);
    const std::string tag = "$" + std::to_string(id) + " ";
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      const auto line = port.read_line(0.2);
      if (line && line->rfind(tag, 0) == 0) {
        const std::string rest = line->substr(tag.size());
        if (rest.rfind("ok", 0) != 0) throw std::runtime_error("the arm refused '" + body + "': " + rest + " (" + error_meaning(rest.substr(0, 3)) + ")");
        return rest;
      }
    }
    throw std::runtime_error("no reply from the arm to '" + body + "' within " + std::to_string(int(timeout_s)) + " s");
  }
};

UarmDriver::UarmDriver(const std::string& device, const RobotProfile& profile, DriverOptions options)
    : impl_(std::make_unique<Impl>(device, profile, options)) {}
UarmDriver::~UarmDriver() = default;

void UarmDriver::wait_ready() {
  const auto deadline = Clock::now() + std::chrono::duration<double>(impl_->options.ready_timeout_s);
  while (Clock::now() < deadline) {
    const auto line = impl_->port.read_line(0.2);
    if (line && line->rfind(impl_->options.ready_prefix, 0) == 0) return;
  }
  throw std::runtime_error("no ready line ('" + impl_->options.ready_prefix + "') from the arm on " + impl_->port.device() + " within " +
                           std::to_string(int(impl_->options.ready_timeout_s)) + " s");
}

StreamResult UarmDriver::stream(const GcodeProgram& program, std::size_t from, bool lift_first, StreamControl* control,
                                const std::function<void(const StreamProgress&)>& progress) {
  StreamResult result;
  const std::size_t n = program.lines.size();
  std::vector<bool> acked(n, false);
  std::vector<int> resends(n, 0);
  std::map<int, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of[program.ids[i]] = i;
  auto first_unacked = [&] {
    std::size_t i = from;
    while (i < n && acked[i]) ++i;
    return i;
  };
  auto report = [&] {
    if (!progress) return;
    StreamProgress p;
    p.lines_total = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (i < from || acked[i]) ++p.lines_done;
      else p.eta_s += program.seconds[i];
    }
    progress(p);
  };
  const double lift = impl_->profile.pen_lift_mm;
  auto xyz = [](const Vec3& p) {
    char buf[80];
    std::snprintf(buf, sizeof(buf), "X%.2f Y%.2f Z%.2f", p.x(), p.y(), p.z());
    return std::string(buf);
  };
  try {
    if (lift_first && from > 0) {
      // Where the arm stands, straight up, over the last acknowledged target, and down onto it.
      Vec3 here = program.target[from - 1];
      try {
        static const std::regex pos(R"(X(-?[\d.]+) Y(-?[\d.]+) Z(-?[\d.]+))");
        std::smatch m;
        const std::string r = impl_->command("P2220", 5.0);
        if (std::regex_search(r, m, pos)) here = Vec3(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
      } catch (const std::runtime_error&) {
      }
      // A line the arm ran whose acknowledgement was lost with the link: the arm stands at its target.
      if (from < n && program.motion[from] && (here - program.target[from]).norm() < 0.05 && (program.target[from] - program.target[from - 1]).norm() > 0.05) {
        acked[from] = true;
        ++from;
      }
      const Vec3 back = program.target[from - 1];
      const std::string f = " F" + std::to_string(int(impl_->profile.gcode.max_feedrate));
      impl_->command("G1 " + xyz(here + Vec3(0, 0, lift)) + f, impl_->options.reply_timeout_s);
      impl_->command("G1 " + xyz(back + Vec3(0, 0, lift)) + f, impl_->options.reply_timeout_s);
      impl_->command("G1 " + xyz(back) + f, impl_->options.reply_timeout_s);
    }
    std::size_t next = from;
    std::deque<std::size_t> in_flight;
    std::size_t rewind = n;  // the earliest line the firmware turned away, to send again
    bool paused = false;
    auto silent_since = Clock::now();
    report();
    while (true) {
      if (control && control->abort) {
        // Let what is in flight finish, then pen up and home.
        impl_->command("S1000 V0", 5.0);
        while (!in_flight.empty()) {
          const auto line = impl_->port.read_line(impl_->options.reply_timeout_s);
          if (!line) break;
          if (line->size() > 1 && (*line)[0] == '$') {
            const int id = std::atoi(line->c_str() + 1);
            auto it = index_of.find(id);
            if (it != index_of.end()) {
              if (line->find(" ok") != std::string::npos) acked[it->second] = true;
              in_flight.erase(std::remove(in_flight.begin(), in_flight.end(), it->second), in_flight.end());
            }
          }
        }
        impl_->command("S1000 V1", 5.0);
        const std::size_t last = first_unacked();
        const Vec3 at = last > 0 ? program.target[last - 1] : impl_->profile.home_mm;
        impl_->command("G1 " + xyz(at + Vec3(0, 0, lift)) + " F100", impl_->options.reply_timeout_s);
        impl_->command("G1 " + xyz(impl_->profile.home_mm) + " F100", impl_->options.reply_timeout_s);
        result.aborted = true;
        result.next_line = first_unacked();
        return result;
      }
      const bool want_pause = control && control->pause;
      if (want_pause != paused) {
        impl_->command(want_pause ? "S1000 V0" : "S1000 V1", 5.0);
        paused = want_pause;
      }
      if (rewind < n && in_flight.empty()) {
        for (std::size_t j = rewind + 1; j < n; ++j) {
          if (acked[j]) throw std::runtime_error("the firmware ran line " + std::to_string(program.ids[j]) + " before line " + std::to_string(program.ids[rewind]) + " after a full buffer");
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(impl_->options.busy_backoff_s));
        next = rewind;
        rewind = n;
      }
      while (!paused && rewind == n && in_flight.size() < std::size_t(impl_->options.window) && next < n) {
        impl_->port.write_line(program.lines[next]);
        in_flight.push_back(next++);
      }
      if (next >= n && in_flight.empty() && rewind == n) break;
      const auto line = impl_->port.read_line(0.2);
      if (!line) {
        if (!in_flight.empty() && std::chrono::duration<double>(Clock::now() - silent_since).count() > impl_->options.reply_timeout_s) {
          result.error = "no reply from the arm for " + std::to_string(int(impl_->options.reply_timeout_s)) + " s (waiting for line " +
                         std::to_string(program.ids[in_flight.front()]) + ")";
          result.next_line = first_unacked();
          return result;
        }
        continue;
      }
      silent_since = Clock::now();
      static const std::regex reply(R"(^\$(\d+) (ok|E\d+).*$)");
      std::smatch m;
      if (!std::regex_match(*line, m, reply)) continue;  // events, echoes and noise
      const auto it = index_of.find(std::stoi(m[1]));
      if (it == index_of.end()) continue;
      const std::size_t i = it->second;
      const auto pos = std::find(in_flight.begin(), in_flight.end(), i);
      if (pos == in_flight.end()) continue;  // a reply to a line no longer in flight
      in_flight.erase(pos);
      const std::string code = m[2];
      if (code == "ok") {
        acked[i] = true;
        report();
      } else if (code == "E23" || code == "E20" || code == "E21") {
        if (++resends[i] > impl_->options.max_resends) {
          result.error = "line " + std::to_string(program.ids[i]) + " ('" + program.lines[i] + "'): " + code + " " + error_meaning(code) + ", " +
                         std::to_string(resends[i]) + " times";
          result.next_line = first_unacked();
          return result;
        }
        rewind = std::min(rewind, i);
      } else {
        result.error = "line " + std::to_string(program.ids[i]) + " ('" + program.lines[i] + "'): " + code + " " + error_meaning(code) + "; stopped";
        result.next_line = first_unacked();
        return result;
      }
    }
    result.completed = true;
    result.next_line = n;
  } catch (const PortClosed& e) {
    result.disconnected = true;
    result.next_line = first_unacked();
    result.error = std::string(e.what()) + " after line " + (result.next_line > 0 ? std::to_string(program.ids[result.next_line - 1]) : std::string("(none)"));
  }
  return result;
}

}  // namespace aisketch
