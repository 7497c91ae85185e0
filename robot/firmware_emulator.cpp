#include "robot/firmware_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <regex>
#include <stdexcept>
#include <thread>

#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware_time_estimator.hpp"

namespace aisketch {

using Clock = std::chrono::steady_clock;

struct FirmwareEmulator::Impl {
  RobotProfile profile;
  EmulatorOptions options;
  UarmKinematics kin;
  int master = -1, slave = -1;
  std::string device;
  std::thread thread;
  std::atomic<bool> stop{false}, closed{false};
  mutable std::mutex mutex;
  std::vector<ExecutedMove> executed;
  Vec3 position;
  struct Motion {
    int id;
    Vec3 to;
    double seconds;
  };
  std::deque<Motion> queue;
  Clock::time_point motion_end;
  bool moving = false, powered = true, corrupted_once = false, busy_once = false;
  Clock::time_point busy_until = Clock::time_point::min();
  std::string inbox;

  Impl(const RobotProfile& p, EmulatorOptions o) : profile(p), options(o), kin(p), position(p.home_mm) {}

  void reply(const std::string& text) {
    if (closed) return;
    if (options.faults.reply_delay_s > 0) std::this_thread::sleep_for(std::chrono::duration<double>(options.faults.reply_delay_s));
    const std::string line = text + "\n";
    if (::write(master, line.data(), line.size()) < 0) closed = true;
  }

  double motion_seconds(const Vec3& from, const Vec3& to, double f) const {
    JointAngles a, b;
    if (kin.solve(from, a) != LimitViolation::None || kin.solve(to, b) != LimitViolation::None) return 0.0;
    const double unit = profile.gcode.joint_unit_deg;
    const double L = std::sqrt(std::pow(b.base - a.base, 2) + std::pow(b.lower - a.lower, 2) + std::pow(b.upper - a.upper, 2)) / unit;
    const BlockLimits lim = firmware_block_limits(std::clamp(f, 1e-3, profile.gcode.max_feedrate));
    return block_time(L, 0, 0, lim.speed, lim.accel) * options.time_scale;
  }

  void handle(std::string line) {
    static const std::regex id_re(R"(^#(\d+)\s+(.*)$)");
    std::smatch m;
    if (!std::regex_match(line, m, id_re)) return;  // not a numbered command: the firmware ignores it
    const int id = std::stoi(m[1]);
    std::string body = m[2];
    if (!powered) return;
    if (id == options.faults.corrupt_line && !corrupted_once) {
      corrupted_once = true;
      // A byte lost on the wire: the letter of the second word, which leaves the line malformed. (A lost
      // digit would leave a valid, wrong line that no firmware without checksums can detect.)
      const auto sp = body.find(' ', body.find(' ') + 1);
      if (sp != std::string::npos && sp + 1 < body.size()) body.erase(sp + 1, 1);
    }
    const auto chars = std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; });
    if (chars > options.max_line_chars) return reply("$" + std::to_string(id) + " E21");
    if (id == options.faults.power_loss_at) {
      powered = false;
      queue.clear();
      moving = false;
      return reply("$" + std::to_string(id) + " E24");
    }
    static const std::regex word(R"(([A-Z])(-?\d+(?:\.\d+)?))");
    const std::string code = body.substr(0, body.find(' '));
    std::map<char, double> w;
    for (auto it = std::sregex_iterator(body.begin() + long(code.size()), body.end(), word); it != std::sregex_iterator(); ++it) {
      w[(*it)[1].str()[0]] = std::stod((*it)[2]);
    }
    // Words must be well formed: what the regex did not consume is an error.
    std::string rest = std::regex_replace(body.substr(code.size()), word, "");
    rest.erase(std::remove(rest.begin(), rest.end(), ' '), rest.end());
    if (!rest.empty()) return reply("$" + std::to_string(id) + " E20");
    if (code == "G1" || code == "G0") {
      if (Clock::now() < busy_until || (id == options.faults.busy_at && !busy_once) || int(queue.size()) >= options.queue_lines) {
        if (id == options.faults.busy_at && !busy_once) busy_once = true, busy_until = Clock::now() + std::chrono::milliseconds(50);
        return reply("$" + std::to_string(id) + " E23");
      }
      Vec3 target = queue.empty() ? position : queue.back().to;
      if (w.count('X')) target.x() = w['X'];
      if (w.count('Y')) target.y() = w['Y'];
      if (w.count('Z')) target.z() = w['Z'];
      JointAngles q;
      if (kin.solve(target, q) != LimitViolation::None) return reply("$" + std::to_string(id) + " E22");
      const Vec3 from = queue.empty() ? position : queue.back().to;
      queue.push_back({id, target, motion_seconds(from, target, w.count('F') ? w['F'] : profile.gcode.max_feedrate)});
      return;  // answered when executed
    }
    if (code == "P2220") {
      char buf[96];
      std::snprintf(buf, sizeof(buf), "$%d ok X%.2f Y%.2f Z%.2f", id, position.x(), position.y(), position.z());
      return reply(buf);
    }
    if (code == "M2400" || code == "M204" || code == "S1000" || code == "G2202" || code == "M2019") return reply("$" + std::to_string(id) + " ok");
    reply("$" + std::to_string(id) + " E20");
  }

  void step_motion() {
    const auto now = Clock::now();
    if (moving && now >= motion_end) {
      const Motion done = queue.front();
      queue.pop_front();
      {
        std::lock_guard<std::mutex> lock(mutex);
        executed.push_back({done.id, position, done.to});
        position = done.to;
      }
      moving = false;
      reply("$" + std::to_string(done.id) + " ok");
      if (done.id == options.faults.disconnect_after) {
        std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the acknowledgement gets out first
        closed = true;
        queue.clear();  // the arm stops where it is; what was queued is lost with the link
        ::close(slave);
        slave = -1;
        ::close(master);
        master = -1;
        return;
      }
    }
    if (!moving && !queue.empty() && powered) {
      moving = true;
      motion_end = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(queue.front().seconds));
    }
  }

  void run() {
    if (options.faults.garbage_at_start) {
      const std::string noise = "\x7f\x03garbage\xff\r\n$$ ok\n";
      if (::write(master, noise.data(), noise.size()) < 0) closed = true;
    }
    reply("@1");
    while (!stop && !closed) {
      pollfd p{master, POLLIN, 0};
      int wait_ms = 5;
      ::poll(&p, 1, wait_ms);
      if (p.revents & POLLIN) {
        char buf[512];
        const ssize_t n = ::read(master, buf, sizeof(buf));
        if (n > 0) inbox.append(buf, std::size_t(n));
      }
      for (auto nl = inbox.find('\n'); nl != std::string::npos; nl = inbox.find('\n')) {
        std::string line = inbox.substr(0, nl);
        inbox.erase(0, nl + 1);
        while (!line.empty() && line.back() == '\r') line.pop_back();
        handle(line);
        if (closed) return;
      }
      step_motion();
    }
  }
};

FirmwareEmulator::FirmwareEmulator(const RobotProfile& profile, EmulatorOptions options) : impl_(std::make_unique<Impl>(profile, options)) {
  reconnect();
}

const std::string& FirmwareEmulator::reconnect() {
  impl_->stop = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  if (impl_->slave >= 0) ::close(impl_->slave), impl_->slave = -1;
  if (impl_->master >= 0) ::close(impl_->master), impl_->master = -1;
  if (impl_->closed) impl_->options.faults.disconnect_after = -1;
  impl_->stop = false;
  impl_->closed = false;
  impl_->inbox.clear();
  impl_->master = posix_openpt(O_RDWR | O_NOCTTY);
  if (impl_->master < 0 || grantpt(impl_->master) != 0 || unlockpt(impl_->master) != 0) throw std::runtime_error("cannot create a pseudo-terminal for the emulator");
  impl_->device = ptsname(impl_->master);
  // Keep the slave open (raw) so the master never sees a hang-up between driver connections.
  impl_->slave = ::open(impl_->device.c_str(), O_RDWR | O_NOCTTY);
  termios tio{};
  tcgetattr(impl_->slave, &tio);
  cfmakeraw(&tio);
  tcsetattr(impl_->slave, TCSANOW, &tio);
  impl_->thread = std::thread([this] { impl_->run(); });
  return impl_->device;
}

FirmwareEmulator::~FirmwareEmulator() {
  impl_->stop = true;
  if (impl_->thread.joinable()) impl_->thread.join();
  if (impl_->slave >= 0) ::close(impl_->slave);
  if (impl_->master >= 0) ::close(impl_->master);
}

const std::string& FirmwareEmulator::device() const { return impl_->device; }

std::vector<ExecutedMove> FirmwareEmulator::executed() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->executed;
}

Vec3 FirmwareEmulator::position() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->position;
}

bool FirmwareEmulator::disconnected() const { return impl_->closed; }

}  // namespace aisketch
