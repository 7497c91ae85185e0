#include "robot/uarm_driver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware_time_estimator.hpp"
#include "robot/firmware_vocabulary.hpp"
#include "robot/gcode_parser.hpp"
#include "robot/serial_port.hpp"

namespace aisketch {

namespace {

using Clock = std::chrono::steady_clock;
using firmware::meaning;

}  // namespace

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
    p.ready_s.push_back(std::size_t(c.line_no) <= ready.size() ? ready[std::size_t(c.line_no - 1)] : (p.ready_s.empty() ? 0.0 : p.ready_s.back()));
  }
  return p;
}

struct UarmDriver::Impl {
  SerialPort port;
  RobotProfile profile;
  DriverOptions options;
  int control_id = 900000;
  Impl(const std::string& device, const RobotProfile& p, DriverOptions o) : port(device), profile(p), options(o) {}

  std::deque<std::string> stash;  // lines read while waiting for a control reply, for the stream

  std::optional<std::string> read_line(double timeout_s) {
    if (!stash.empty()) {
      std::string line = stash.front();
      stash.pop_front();
      return line;
    }
    return port.read_line(timeout_s);
  }

  // Sends one control command and waits for its own reply; other lines are kept for the stream.
  std::string command(const std::string& body, double timeout_s) {
    const int id = ++control_id;
    port.write_line("#" + std::to_string(id) + " " + body);
    const std::string tag = "$" + std::to_string(id) + " ";
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      const auto line = port.read_line(0.2);
      if (line && line->rfind(tag, 0) != 0) stash.push_back(*line);
      if (line && line->rfind(tag, 0) == 0) {
        const std::string rest = line->substr(tag.size());
        if (rest.rfind(firmware::kOk, 0) != 0) throw std::runtime_error("the arm refused '" + body + "': " + rest + " (" + meaning(rest.substr(0, 3)) + ")");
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
  const DriverOptions& opt = impl_->options;
  StreamResult result;
  const std::size_t n = program.lines.size();
  std::vector<bool> acked(n, false), sent(n, false);
  std::vector<int> resends(n, 0);
  std::map<int, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of[program.ids[i]] = i;
  // The board's clock, in model seconds since the stream (re)started. Each line sent gets the time the
  // board will have taken it (planned it and gone on to the next) and the time its motion will have
  // run: no earlier than it was sent, and one model step (stretched by the slack) after the line
  // before, so that a line sent late shifts what follows instead of the prediction running ahead.
  Clock::time_point t0 = Clock::now();
  std::size_t chain_base = from;  // the first line of the current chain
  std::vector<double> taken_at(n, 0.0), done_at(n, 0.0);
  auto board_time = [&] { return std::chrono::duration<double>(Clock::now() - t0).count() / opt.time_scale; };
  // The margin has a floor in wall-clock time too (20 ms), for a sped-up emulator on a loaded machine.
  const double margin_s = std::max(opt.pace_margin_s, 0.02 / opt.time_scale);
  const double stretch = 1.0 + opt.pace_slack;
  auto predict = [&](std::size_t k, double now_s) {
    const bool first = k == chain_base;
    const double ready_before = k > 0 ? program.ready_s[k - 1] : 0.0;
    const double taken_before = first ? 0.0 : taken_at[k - 1], done_before = first ? 0.0 : done_at[k - 1];
    taken_at[k] = std::max(now_s, taken_before + stretch * std::max(0.0, program.ready_s[k] - ready_before));
    done_at[k] = std::max(done_before, taken_at[k]) + stretch * program.seconds[k];
  };
  auto taken = [&](std::size_t i) { return acked[i] || board_time() >= taken_at[i] + margin_s; };
  auto run = [&](std::size_t i) { return acked[i] || board_time() >= done_at[i] + margin_s; };
  auto first_unacked = [&] {
    std::size_t i = from;
    while (i < n && acked[i]) ++i;
    return i;
  };
  std::size_t last_done_reported = n + 1;
  auto report = [&](bool force) {
    if (!progress) return;
    StreamProgress p;
    p.lines_total = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (i < from || acked[i] || (sent[i] && run(i))) ++p.lines_done;
      else p.eta_s += program.seconds[i];
    }
    if (!force && p.lines_done == last_done_reported) return;
    last_done_reported = p.lines_done;
    progress(p);
  };
  const double lift = impl_->profile.pen_lift_mm;
  auto xyz = [](const Vec3& p) {
    char buf[80];
    std::snprintf(buf, sizeof(buf), "X%.2f Y%.2f Z%.2f", p.x(), p.y(), p.z());
    return std::string(buf);
  };
  std::size_t next = from;
  try {
    // Replies still pending from an earlier stream (a previous job's lines share these numbers) would
    // be taken for this one's.
    impl_->stash.clear();
    while (impl_->port.read_line(0.001)) {
    }
    if (lift_first && from > 0) {
      // Where the arm stands, straight up, over the last line it ran, and down onto it.
      Vec3 here = program.target[from - 1];
      bool known = false;
      try {
        static const std::regex pos(R"(X(-?[\d.]+) Y(-?[\d.]+) Z(-?[\d.]+))");
        std::smatch m;
        const std::string r = impl_->command(firmware::kQueryPosition, 5.0);
        if (std::regex_search(r, m, pos)) here = Vec3(std::stod(m[1]), std::stod(m[2]), std::stod(m[3])), known = true;
      } catch (const std::runtime_error&) {
      }
      // `from` is predicted; the line the arm last ran is the one nearest to it whose target is where
      // the arm stands (motion lines only, so a line that does not move cannot be taken for it).
      if (known) {
        const std::size_t reach = 64;
        std::size_t best = from - 1;
        long best_gap = -1;
        for (std::size_t k = from - 1 >= reach ? from - 1 - reach : 0; k < n && k <= from - 1 + reach; ++k) {
          if (!program.motion[k] || (program.target[k] - here).norm() >= 0.05) continue;
          const long gap = std::labs(long(k) - long(from - 1));
          if (best_gap < 0 || gap < best_gap || (gap == best_gap && k > best)) best = k, best_gap = gap;
        }
        if (best_gap >= 0) from = best + 1;
      }
      next = from;
      const Vec3 back = program.target[from - 1];
      const std::string f = " F" + std::to_string(int(impl_->profile.gcode.max_feedrate));
      impl_->command("G1 " + xyz(here + Vec3(0, 0, lift)) + f, opt.reply_timeout_s);
      impl_->command("G1 " + xyz(back + Vec3(0, 0, lift)) + f, opt.reply_timeout_s);
      impl_->command("G1 " + xyz(back) + f, opt.reply_timeout_s);
    }
    chain_base = from;
    std::size_t rewind = n;  // the earliest line the firmware turned away, to send again once the arm is idle
    bool paused = false;
    auto last_heard = Clock::now();
    t0 = Clock::now();
    report(true);
    while (true) {
      std::size_t last_sent = next > from ? next - 1 : from;
      if (control && control->abort) {
        // Let what was sent finish (the answers come once the arm is idle), then pen up and home.
        impl_->command(firmware::kPauseQueue, 5.0);
        while (std::any_of(sent.begin(), sent.end(), [&](bool b) { return b; })) {
          const auto line = impl_->read_line(opt.reply_timeout_s);
          if (!line) break;
          if (line->size() > 1 && (*line)[0] == '$') {
            auto it = index_of.find(std::atoi(line->c_str() + 1));
            if (it != index_of.end() && sent[it->second]) {
              if (line->find(" ok") != std::string::npos) acked[it->second] = true;
              sent[it->second] = false;
            }
          }
        }
        impl_->command(firmware::kResumeQueue, 5.0);
        const std::size_t last = first_unacked();
        const Vec3 at = last > 0 ? program.target[last - 1] : impl_->profile.home_mm;
        impl_->command("G1 " + xyz(at + Vec3(0, 0, lift)) + " F100", opt.reply_timeout_s);
        impl_->command("G1 " + xyz(impl_->profile.home_mm) + " F100", opt.reply_timeout_s);
        result.aborted = true;
        result.next_line = first_unacked();
        return result;
      }
      const bool want_pause = control && control->pause;
      if (want_pause != paused) {
        impl_->command(want_pause ? firmware::kPauseQueue : firmware::kResumeQueue, 5.0);
        paused = want_pause;
      }
      const bool waiting = std::any_of(sent.begin(), sent.end(), [&](bool b) { return b; });
      if (rewind < n && !waiting) {
        // The arm is idle and every answer is in: resend from the refused line, unless a later one ran.
        for (std::size_t j = rewind + 1; j < n; ++j) {
          if (acked[j]) {
            result.error = "line " + std::to_string(program.ids[rewind]) + " was refused and line " + std::to_string(program.ids[j]) +
                           " after it had already run; the drawing has a gap at line " + std::to_string(program.ids[rewind]);
            result.next_line = rewind;
            return result;
          }
        }
        std::this_thread::sleep_for(std::chrono::duration<double>(opt.busy_backoff_s));
        next = rewind;
        rewind = n;
        // The board starts again from rest: its clock restarts at the resent line.
        chain_base = next;
        t0 = Clock::now();
      }
      // Send while what the board has not yet taken fits its receive buffer and its queue.
      while (!paused && rewind == n && next < n) {
        std::size_t bytes = program.lines[next].size() + 1, lines = 1;
        for (std::size_t k = next; k-- > from && sent[k] && !taken(k);) bytes += program.lines[k].size() + 1, ++lines;
        if (next > from && (bytes > std::size_t(opt.rx_bytes) || lines > std::size_t(opt.window))) break;
        impl_->port.write_line(program.lines[next]);
        predict(next, board_time());
        sent[next++] = true;
      }
      last_sent = next > from ? next - 1 : from;
      report(false);
      const bool outstanding = std::any_of(sent.begin(), sent.end(), [&](bool b) { return b; });
      if (next >= n && !outstanding && rewind == n) break;
      // Wake when the oldest line the board has not taken is due to be taken, so the next goes out in time.
      double wait_s = 0.01;
      std::size_t oldest = next;
      for (std::size_t k = next; k-- > from && sent[k] && !taken(k);) oldest = k;
      if (oldest < next) wait_s = std::clamp((taken_at[oldest] + margin_s - board_time()) * opt.time_scale, 0.001, 0.01);
      const auto line = impl_->read_line(wait_s);
      if (!line) {
        const double due = (done_at[std::min(last_sent, n - 1)] + margin_s) * opt.time_scale;
        const double quiet = std::chrono::duration<double>(Clock::now() - last_heard).count();
        const double since_start = std::chrono::duration<double>(Clock::now() - t0).count();
        if (outstanding && !paused && quiet > opt.reply_timeout_s && since_start > due + opt.reply_timeout_s) {
          std::size_t waiting_for = 0;
          while (waiting_for < n && !sent[waiting_for]) ++waiting_for;
          result.error = "no reply from the arm for " + std::to_string(int(opt.reply_timeout_s)) + " s past the drawing's predicted end (waiting for line " +
                         std::to_string(program.ids[std::min(waiting_for, n - 1)]) + ")";
          result.next_line = first_unacked();
          return result;
        }
        continue;
      }
      last_heard = Clock::now();
      static const std::regex reply(R"(^\$(\d{1,9}) (ok|E\d+).*$)");
      std::smatch m;
      if (!std::regex_match(*line, m, reply)) continue;  // events, echoes and noise
      const auto it = index_of.find(std::stoi(m[1]));
      if (it == index_of.end()) continue;
      const std::size_t i = it->second;
      if (!sent[i]) continue;  // a reply to a line no longer in flight
      sent[i] = false;
      const std::string code = m[2];
      if (code == firmware::kOk) {
        acked[i] = true;
      } else if (firmware::worth_resending(code)) {
        if (++resends[i] > opt.max_resends) {
          result.refusal = code;
          result.error = "line " + std::to_string(program.ids[i]) + " ('" + program.lines[i] + "'): " + code + " " + meaning(code) + ", " +
                         std::to_string(resends[i]) + " times";
          result.next_line = first_unacked();
          return result;
        }
        rewind = std::min(rewind, i);
      } else {
        result.refusal = code;
          result.error = "line " + std::to_string(program.ids[i]) + " ('" + program.lines[i] + "'): " + code + " " + meaning(code) + "; stopped";
        result.next_line = std::min(first_unacked(), i);
        return result;
      }
    }
    result.completed = true;
    result.next_line = n;
    report(true);
  } catch (const PortClosed& e) {
    result.disconnected = true;
    // The answers never came (the arm was not idle): the model says how far it got.
    std::size_t k = first_unacked();
    while (k < next && k < n && sent[k] && run(k)) ++k;
    result.next_line = k;
    result.error = std::string(e.what()) + " after line " + (k > 0 ? std::to_string(program.ids[k - 1]) : std::string("(none)")) + " (predicted)";
  }
  return result;
}

}  // namespace aisketch
