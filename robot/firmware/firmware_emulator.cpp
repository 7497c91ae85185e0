#include "robot/firmware/firmware_emulator.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "robot/firmware/firmware_interpreter.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/firmware/firmware_vocabulary.hpp"
#include "robot/firmware/grbl_planner.hpp"

namespace aisketch {

using Clock = std::chrono::steady_clock;

namespace {

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// "#12 G1 X…" → 12; -1 without a number.
int line_id(const std::string& line) {
  if (line.size() < 2 || line[0] != '#') return -1;
  return std::atoi(line.c_str() + 1);
}

}  // namespace

struct FirmwareEmulator::Impl {
  RobotProfile profile;
  EmulatorOptions options;
  FirmwareCpu cpu;
  int master = -1, slave = -1;
  std::string device;
  std::thread thread;
  std::atomic<bool> stop{false}, closed{false};
  mutable std::mutex mutex;  // guards executed, position and stats
  std::vector<ExecutedMove> executed;
  Vec3 position;
  EmulatorStats stats;

  // The board.
  std::optional<FirmwareInterpreter> interpreter;
  std::optional<GrblPlanner> planner;
  std::string rx;                 // the serial receive buffer
  std::string line_buffer;        // protocol.c's line being read
  std::deque<std::string> queue;  // commands waiting for the main loop
  struct Record {                 // a command the main loop took, in order, until its motion has run
    int id = -1;
    bool motion = false;
    Vec3 from{0, 0, 0}, to{0, 0, 0};
    int outstanding = 0;   // its blocks not yet run
    bool planned = false;  // every piece handed to the planner
  };
  std::deque<Record> records;
  long next_record = 0, first_record = 0;
  std::vector<FirmwarePiece> pieces;  // of the command in mc_line
  std::size_t next_piece = 0;
  bool in_line = false;
  Clock::time_point main_free_at;
  bool stepper_busy = false;
  bool running = false;  // the stepper in a cycle: it runs blocks back to back until it runs dry
  Clock::time_point block_end;
  long block_record = -1;
  std::optional<Clock::time_point> last_block_end;
  ExecutedBlock last_started;
  std::vector<int> pending_oks;
  bool powered = true, corrupted_once = false, busy_once = false;
  Clock::time_point busy_until = Clock::time_point::min();

  double eeprom_g0_accel;     // survives power-ups and reconnects, as the board's EEPROM does
  std::size_t next_hand = 0;  // the next of options.hand

  Impl(const RobotProfile& p, EmulatorOptions o)
      : profile(p), options(o), position(p.home_mm), eeprom_g0_accel(firmware_setup(p).board_g0_accel) {
    if (options.cpu) cpu = FirmwareCpu::avr();
    stats.g0_accel = eeprom_g0_accel;
    power_up(position);
  }

  // The board's state at power-up with the tool at `at` (the step origin).
  void power_up(const Vec3& at) {
    interpreter.emplace(profile, at, eeprom_g0_accel);
    planner.emplace(GrblPlanner::Settings{}, [this](const ExecutedBlock& b) { last_started = b; });
    queue.clear();
    records.clear();
    first_record = next_record;
    pieces.clear();
    in_line = false;
    stepper_busy = false;
    last_block_end.reset();
    rx.clear();
    line_buffer.clear();
  }

  // Replies go out in order; a delayed link holds each one back without stopping the board.
  std::deque<std::pair<Clock::time_point, std::string>> outbox;
  void reply(const std::string& text) {
    if (closed) return;
    const auto due = Clock::now() + seconds(options.faults.reply_delay_s);
    outbox.emplace_back(outbox.empty() ? due : std::max(due, outbox.back().first), text + "\n");
    send_due();
  }
  void send_due() {
    while (!closed && !outbox.empty() && outbox.front().first <= Clock::now()) {
      const std::string& line = outbox.front().second;
      if (::write(master, line.data(), line.size()) < 0) closed = true;
      outbox.pop_front();
    }
  }
  void reply(int id, const std::string& what) {
    std::string text(1, '$');
    text += std::to_string(id);
    text += ' ';
    text += what;
    reply(text);
  }

  int occupied() const { return planner->count() + (stepper_busy ? 1 : 0); }
  bool has_complete_line() const {
    return line_buffer.find('\n') != std::string::npos || rx.find('\n') != std::string::npos;
  }

  // A line read from the receive buffer: answered now (P/S, refusals) or queued for the main loop.
  void ingest(std::string line) {
    while (!line.empty() && line.back() == '\r') line.pop_back();
    const int id = line_id(line);
    if (id < 0 || !powered) return;  // not a numbered command: the firmware ignores it
    if (id == options.faults.corrupt_line && !corrupted_once) {
      corrupted_once = true;
      // A byte lost on the wire: the letter of the second word, which leaves the line malformed. (A lost
      // digit would leave a valid, wrong line that no firmware without checksums can detect.)
      std::size_t sp = line.find(' ');
      for (int k = 0; k < 2 && sp != std::string::npos; ++k) sp = line.find(' ', sp + 1);
      if (sp != std::string::npos && sp + 1 < line.size()) line.erase(sp + 1, 1);
    }
    const auto chars = std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; });
    if (chars > options.max_line_chars) return reply(id, firmware::code(firmware::Error::BadParameters));
    if (id == options.faults.power_loss_at) {
      powered = false;
      power_up(position);
      return reply(id, firmware::code(firmware::Error::PowerLost));
    }
    const std::optional<std::string> body = firmware_preprocess(line);
    if (!body) return reply(id, firmware::code(firmware::Error::NotRecognized));
    const std::string cmd = body->substr(std::min(body->size(), std::to_string(id).size() + 1));
    if (!cmd.empty() && (cmd[0] == 'P' || cmd[0] == 'S')) {
      if (cmd.rfind(firmware::kQueryPosition, 0) == 0) {
        // The motors released, the user's hand has moved the arm to its next spot.
        if (!interpreter->motors_on() && next_hand < options.hand.size()) {
          std::lock_guard<std::mutex> lock(mutex);
          position = options.hand[next_hand++];
        }
        char buf[96];
        std::snprintf(buf, sizeof(buf), "$%d ok X%.2f Y%.2f Z%.2f", id, position.x(), position.y(), position.z());
        return reply(buf);
      }
      return reply(id, firmware::kOk);
    }
    const bool busy_fault = id == options.faults.busy_at && !busy_once;
    if (Clock::now() < busy_until || busy_fault || int(queue.size()) >= options.queue_lines) {
      if (busy_fault) busy_once = true, busy_until = Clock::now() + std::chrono::milliseconds(50);
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.busy_replies;
      return reply(id, firmware::code(firmware::Error::BufferFull));
    }
    queue.push_back(line);
  }

  // The main loop takes the next queued command: interprets it and starts handing its pieces on.
  void start_command(const Clock::time_point now) {
    const std::string line = queue.front();
    queue.pop_front();
    main_free_at = std::max(main_free_at, now) + seconds(cpu.line_s * options.time_scale);
    const int id = line_id(line);
    const Vec3 from = interpreter->commanded_mm();
    const bool motors_were_on = interpreter->motors_on();
    const FirmwareLine fl = interpreter->interpret(line, id);
    if (fl.error) return reply(id, fl.error->code);
    if (fl.saves_settings) {
      eeprom_g0_accel = interpreter->g0_accel();
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.setting_saves;
      stats.g0_accel = eeprom_g0_accel;
    }
    if (!motors_were_on && interpreter->motors_on()) {
      // M17 after a release: update_motor_position() counts steps from where the encoders say the arm is
      // (plan_sync_position, gc_sync_position). Nothing moved with the motors off, so the ring is empty.
      interpreter.emplace(profile, position, eeprom_g0_accel);
      planner.emplace(GrblPlanner::Settings{}, [this](const ExecutedBlock& b) { last_started = b; });
      last_block_end.reset();
    }
    Record r;
    r.id = id;
    r.motion = fl.mode >= 0;
    r.from = from;
    r.to = fl.target;
    records.push_back(r);
    ++next_record;
    pieces = fl.pieces;
    next_piece = 0;
    in_line = true;
  }

  bool blocked() const { return in_line && next_piece < pieces.size() && occupied() >= FirmwareLimits::kPlannerBlocks; }
  bool main_has_work() const { return in_line || !queue.empty() || has_complete_line(); }

  // One step of the main loop at time t: hand on a piece, finish a command, or read the receive buffer
  // and take the next queued command.
  void main_step(const Clock::time_point t) {
    if (in_line) {
      if (next_piece == pieces.size()) {
        in_line = false;
        records.back().planned = true;
        return;
      }
      const FirmwarePiece& p = pieces[next_piece++];
      main_free_at = t + seconds(cpu.piece_s * options.time_scale);
      if (planner->add(p.steps, p.feed, p.accel, int(next_record - 1))) ++records.back().outstanding;
      return;
    }
    // Not blocked: the receive buffer is read into lines, which are answered or queued.
    line_buffer += rx;
    rx.clear();
    for (auto nl = line_buffer.find('\n'); nl != std::string::npos; nl = line_buffer.find('\n')) {
      std::string line = line_buffer.substr(0, nl);
      line_buffer.erase(0, nl + 1);
      ingest(line);
      if (closed) return;
    }
    if (!queue.empty()) start_command(t);
  }

  // The stepper runs blocks back to back while it has them; once dry, it starts again when the ring is
  // full or the main loop has nothing left to parse (Grbl's cycle start).
  void try_start(const Clock::time_point t) {
    if (stepper_busy || planner->empty() || !powered) return;
    const bool continuing = running && last_block_end;
    if (!(continuing || planner->full() || !main_has_work())) return;
    planner->execute_oldest();
    const Clock::time_point start = continuing ? *last_block_end : t;
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (last_block_end && !continuing)
        stats.starved_s += std::chrono::duration<double>(start - *last_block_end).count() / options.time_scale;
      stats.moving_s += last_started.seconds;
      ++stats.blocks;
    }
    block_end = start + seconds(last_started.seconds * options.time_scale);
    block_record = last_started.block.tag;
    stepper_busy = true;
    running = true;
  }

  void finish_block() {
    const bool was_blocked = blocked();
    stepper_busy = false;
    last_block_end = block_end;
    if (block_record >= first_record) --records[std::size_t(block_record - first_record)].outstanding;
    if (was_blocked) main_free_at = std::max(main_free_at, block_end);  // mc_line gets its slot now
    complete_records();
    if (planner->empty()) running = false;
  }

  // Runs the board's events (block ends, main-loop steps) in time order up to now.
  void advance(const Clock::time_point now) {
    const auto never = Clock::time_point::max();
    while (!closed) {
      const auto t_block = stepper_busy ? block_end : never;
      const auto t_main = main_has_work() && !blocked() ? main_free_at : never;
      const auto t_wire = wire.empty() ? never : wire.front().first;
      const auto t = std::min({t_block, t_main, t_wire});
      if (t > now) break;
      if (t_wire == t) {
        byte_arrives(t_wire);
        try_start(t_wire);
      } else if (t_block <= t_main) {
        finish_block();
        if (closed) return;
        try_start(t_block);
      } else {
        main_step(t_main);
        try_start(t_main);
      }
    }
    if (!closed) try_start(now);
  }

  void complete_records() {
    while (!records.empty() && records.front().planned && records.front().outstanding == 0) {
      const Record r = records.front();
      records.pop_front();
      ++first_record;
      if (r.motion) {
        std::lock_guard<std::mutex> lock(mutex);
        executed.push_back({r.id, r.from, r.to});
        position = r.to;
      }
      pending_oks.push_back(r.id);
      if (r.id == options.faults.disconnect_after) {
        disconnect();
        return;
      }
    }
  }

  void disconnect() {
    pending_oks.clear();  // the arm was not idle: these were never answered
    closed = true;
    power_up(position);  // the arm stops where it is; what was queued is lost with the link
    ::close(slave);
    slave = -1;
    ::close(master);
    master = -1;
  }

  void flush_oks_when_idle() {
    if (stepper_busy || !planner->empty() || in_line) {
      return;
    }
    running = false;
    complete_records();
    if (!records.empty() || closed) return;
    for (const int id : pending_oks) reply(id, firmware::kOk);
    pending_oks.clear();
  }

  // Bytes on their way into the receive buffer, each with the time it reaches the board. What one read
  // returns arrived between this read and the last one; it is spread evenly over that interval, so
  // that the emulator's own scheduling delays on a loaded machine do not look like a host that
  // overran the buffer.
  std::deque<std::pair<Clock::time_point, char>> wire;
  Clock::time_point last_read = Clock::now();

  void receive() {
    pollfd p{master, POLLIN, 0};
    ::poll(&p, 1, 1);
    const auto now = Clock::now();
    if (p.revents & POLLIN) {
      char buf[512];
      const ssize_t n = ::read(master, buf, sizeof(buf));
      const auto span = now - std::max(last_read, now - std::chrono::milliseconds(50));
      for (ssize_t i = 0; i < n; ++i) wire.emplace_back(now - span + span * (i + 1) / n, buf[i]);
    }
    last_read = now;
  }

  // A byte reaches the board: kept when the receive buffer has room, else lost.
  void byte_arrives(const Clock::time_point t) {
    const bool had_work = main_has_work();
    const char c = wire.front().second;
    wire.pop_front();
    if (int(rx.size()) < options.rx_bytes) {
      rx.push_back(c);
      if (!had_work && main_has_work()) main_free_at = std::max(main_free_at, t);  // a line completed at an idle loop
    } else {
      std::lock_guard<std::mutex> lock(mutex);
      ++stats.bytes_lost;
    }
  }

  void run() {
    if (options.faults.garbage_at_start) {
      const std::string noise = "\x7f\x03garbage\xff\r\n$$ ok\n";
      if (::write(master, noise.data(), noise.size()) < 0) closed = true;
    }
    reply(firmware::kStartupEvent);
    main_free_at = Clock::now();
    while (!stop && !closed) {
      receive();
      advance(Clock::now());
      if (closed) return;
      flush_oks_when_idle();
      send_due();
    }
  }
};

FirmwareEmulator::FirmwareEmulator(const RobotProfile& profile, EmulatorOptions options)
    : impl_(std::make_unique<Impl>(profile, options)) {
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
  impl_->rx.clear();
  impl_->line_buffer.clear();
  impl_->outbox.clear();
  impl_->wire.clear();
  impl_->master = posix_openpt(O_RDWR | O_NOCTTY);
  if (impl_->master < 0 || grantpt(impl_->master) != 0 || unlockpt(impl_->master) != 0)
    throw std::runtime_error("cannot create a pseudo-terminal for the emulator");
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

EmulatorStats FirmwareEmulator::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

bool FirmwareEmulator::disconnected() const { return impl_->closed; }

}  // namespace aisketch
