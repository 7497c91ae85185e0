#include "apps/station/robot_terminal.hpp"

#include <httplib.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <regex>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/pipeline/data_paths.hpp"
#include "apps/station/terminal_protocol.hpp"
#include "core/input_error.hpp"

namespace aisketch {

void validate_terminal_options(const TerminalOptions& o) {
  if (!std::regex_match(o.name, std::regex("[A-Za-z0-9_.-]{1,64}")))
    throw InputError("--name must be 1-64 letters, digits, '.', '_' or '-', not '" + o.name + "'");
  if (!std::regex_match(o.server, std::regex("https?://[^/\\s]+/?")))
    throw InputError("--server must look like http://HOST:PORT, not '" + o.server + "'");
  if (o.port.empty()) throw InputError("--port must name a serial device or 'emulator'");
}

struct RobotTerminal::Impl {
  TerminalOptions o;
  std::function<void(const TerminalEvent&)> on_event;
  RobotProfile profile;
  std::unique_ptr<FirmwareEmulator> emulator;
  std::unique_ptr<UarmDriver> driver;
  std::string device;
  httplib::Client client;

  Impl(TerminalOptions options, std::function<void(const TerminalEvent&)> cb)
      : o(std::move(options)),
        on_event(std::move(cb)),
        profile(load_robot_profile(resolve_robot_profile(o.profile))),
        client(o.server) {
    if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
      throw InputError("the terminal streams firmware 4.x G-code; profile '" + o.profile + "' uses " +
                       gcode_dialect_name(profile.gcode.dialect));
    client.set_connection_timeout(3, 0);
    client.set_bearer_token_auth(o.token.c_str());
    client.set_read_timeout(10, 0);
    client.set_write_timeout(10, 0);
    device = o.port;
    if (o.port == "emulator") {
      EmulatorOptions e;
      e.time_scale = 1.0 / o.emulator_speed;
      o.driver.time_scale = e.time_scale;  // the driver paces lines by the emulated arm's clock
      emulator = std::make_unique<FirmwareEmulator>(profile, e);
      device = emulator->device();
    }
  }

  void emit(const std::string& job, const std::string& what, const StreamProgress& p = {},
            const std::string& message = {}) {
    if (on_event) on_event({job, what, p, message});
  }

  UarmDriver& connect() {
    if (!driver) {
      if (emulator && emulator->disconnected()) device = emulator->reconnect();
      auto d = std::make_unique<UarmDriver>(device, profile, o.driver);
      d->wait_ready();
      driver = std::move(d);
    }
    return *driver;
  }

  // POSTs JSON; the reply's status (0 when the server cannot be reached) and body.
  std::pair<int, nlohmann::json> post(const std::string& path, const nlohmann::json& body) {
    auto res = client.Post(path, body.dump(), "application/json");
    if (!res) return {0, nullptr};
    nlohmann::json j = nlohmann::json::parse(res->body, nullptr, false);
    return {res->status, j.is_discarded() ? nlohmann::json() : j};
  }

  std::string base() const { return "/api/terminals/" + o.name; }

  // Sleeps up to `seconds`, waking within 50 ms of a stop; false when stopped.
  static bool nap(double seconds, const std::atomic<bool>& stop) {
    for (double waited = 0; waited < seconds; waited += 0.05) {
      if (stop) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return !stop;
  }

  // The local record of the job's last acknowledged line (written to a temporary, then renamed).
  void save_line(const std::string& job, std::size_t line) {
    if (o.state_file.empty()) return;
    const std::string tmp = o.state_file + ".tmp";
    {
      std::ofstream f(tmp, std::ios::trunc);
      f << nlohmann::json{{"job", job}, {"next_line", line}}.dump() << "\n";
      if (!f) return;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, o.state_file, ec);
  }
  std::size_t saved_line(const std::string& job) const {
    if (o.state_file.empty()) return 0;
    std::ifstream f(o.state_file);
    const nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
    if (!j.is_object() || j.value("job", "") != job) return 0;
    return j.value("next_line", std::size_t(0));
  }

  nlohmann::json progress_body(const std::string& job, const StreamProgress& p, JobState status,
                               const std::string& error = {}) {
    return to_json(ProgressMessage{job, {int64_t(p.lines_done), int64_t(p.lines_total), p.eta_s, status, error}});
  }

  // The final word on a job, retried while the server is away; false when stopped first.
  bool report_final(const std::string& job, const StreamProgress& p, JobState status, const std::string& error,
                    const std::atomic<bool>& stop) {
    for (int attempt = 0;; ++attempt) {
      const auto [code, body] = post(base() + "/progress", progress_body(job, p, status, error));
      if (code != 0 && code < 500) return true;  // accepted, or refused for good (job cancelled meanwhile)
      if (attempt == 0)
        emit(job, "server", p, "server unreachable; will report '" + to_string(status) + "' when it is back");
      if (!nap(1.0, stop)) return false;
    }
  }

  // Streams one job; returns true when it ended (done, failed, cancelled), false when stopped.
  bool draw(const Assignment& a, const std::atomic<bool>& stop) {
    const std::string& job = a.job;
    StreamProgress last;
    GcodeProgram program;
    try {
      if (a.profile != profile.name) {
        throw std::invalid_argument("the job was planned for robot '" + a.profile + "' but this terminal drives '" +
                                    profile.name + "'");
      }
      program = GcodeProgram::parse(a.gcode, profile);
      if (program.lines.empty()) throw std::invalid_argument("the job's G-code has no commands");
    } catch (const std::exception& e) {
      emit(job, "failed", last, e.what());
      report_final(job, last, JobState::Failed, e.what(), stop);
      return true;
    }
    std::size_t from = std::min<std::size_t>(std::size_t(a.from_line), program.lines.size());
    const bool resumed = a.resumed;
    if (resumed) from = std::min(std::max(from, saved_line(job)), program.lines.size());
    last.lines_total = program.lines.size();
    last.lines_done = from;
    emit(job, resumed ? "resume" : "start", last);

    StreamControl control;
    std::mutex m;
    std::condition_variable cv;
    bool finished = false, cancel_seen = false;
    std::thread reporter([&] {
      std::unique_lock lock(m);
      while (!finished) {
        cv.wait_for(lock, std::chrono::duration<double>(o.report_period_s));
        if (finished) break;
        if (stop) control.abort = true;
        const StreamProgress p = last;
        lock.unlock();
        const auto [code, body] = post(base() + "/progress", progress_body(job, p, JobState::Drawing));
        lock.lock();
        if (code == 200 && body.is_object() && body.value("cancel", false)) {
          cancel_seen = true;
          control.abort = true;
        }
      }
    });
    auto on_progress = [&](const StreamProgress& p) {
      {
        std::lock_guard lock(m);
        last = p;
      }
      save_line(job, p.lines_done);
      emit(job, "progress", p);
      if (stop) control.abort = true;
    };
    StreamResult r;
    bool lift = from > 0;
    for (int attempt = 0;; ++attempt) {
      try {
        r = connect().stream(program, from, lift, &control, on_progress);
      } catch (const std::runtime_error& e) {
        r = {};
        r.disconnected = true;
        r.next_line = from;
        r.error = e.what();
      }
      if (!r.disconnected || attempt >= o.reconnects || stop) break;
      driver.reset();
      from = std::max(from, r.next_line);
      lift = true;
      emit(job, "paused", last,
           "arm link lost (" + r.error + "); reconnecting to resume at line " + std::to_string(from));
      if (!emulator) std::this_thread::sleep_for(std::chrono::seconds(2));
    }
    if (r.disconnected) driver.reset();
    {
      std::lock_guard lock(m);
      finished = true;
      last.lines_done = std::max(last.lines_done, r.next_line);
      if (r.completed) last.lines_done = program.lines.size(), last.eta_s = 0;
    }
    save_line(job, last.lines_done);
    cv.notify_all();
    reporter.join();
    if (r.aborted && !cancel_seen) {  // stopped here: leave the job drawing, to be resumed
      post(base() + "/progress", progress_body(job, last, JobState::Drawing));
      return false;
    }
    const JobState status = r.completed ? JobState::Done : cancel_seen ? JobState::Cancelled : JobState::Failed;
    if (!o.state_file.empty()) std::filesystem::remove(o.state_file);
    const std::string error = r.completed || cancel_seen ? "" : r.error.empty() ? "the stream stopped" : r.error;
    // The board never notices a lost step; its encoders, asked after the drawing, do.
    if (r.lost_steps())
      emit(job, "lost-steps", last,
           "the arm's encoders put it " + std::to_string(int(std::lround(*r.end_offset_mm))) +
               " mm from where the drawing ended: it lost steps; lower the speed and acceleration (aisketch calibrate) "
               "and power the arm off and on");
    emit(job, to_string(status), last, error);
    report_final(job, last, status, error, stop);
    return true;
  }

  void connect_arm() {
    try {
      connect();
    } catch (const std::runtime_error& e) {
      throw InputError(std::string("cannot reach the arm: ") + e.what());
    }
  }

  // Registers with the server, waiting while it cannot be reached; false when stopped first.
  bool register_with_server(const std::atomic<bool>& stop) {
    for (bool told = false; !stop;) {
      const auto [code, body] = post(base(), {{"profile", profile.name}});
      if (code == 200 && body.is_object()) {
        if (body.value("robot", "") != profile.name) {
          throw InputError("the server plans for '" + body.value("robot", "") + "' but this terminal drives '" +
                           profile.name + "' (--profile)");
        }
        emit("", "server", {}, "registered with " + o.server);
        return true;
      }
      if (code == 401)
        throw InputError("the server at " + o.server +
                         " refused this terminal's token (pass the station's token file with --token-file)");
      if (code != 0)
        throw InputError("the server at " + o.server + " refused to register this terminal: HTTP " +
                         std::to_string(code));
      if (!told) emit("", "server", {}, "cannot reach " + o.server + "; retrying");
      told = true;
      nap(o.poll_s, stop);
    }
    return false;
  }

  int run(const std::atomic<bool>& stop) {
    connect_arm();
    if (!register_with_server(stop)) return 0;
    int finished = 0;
    bool server_down = false;
    while (!stop && (o.max_jobs < 0 || finished < o.max_jobs)) {
      const auto [code, body] = post(base() + "/next", {{"profile", profile.name}});
      if (code == 200) {
        server_down = false;
        Assignment a;
        try {
          a = assignment_from_json(body);
        } catch (const std::invalid_argument& e) {
          emit("", "server", {}, std::string("the server's assignment is malformed (") + e.what() + "); asking again");
          nap(o.poll_s, stop);
          continue;
        }
        if (draw(a, stop)) ++finished;
        continue;
      }
      if (code == 0 && !server_down) emit("", "server", {}, "cannot reach " + o.server + "; retrying");
      if (code != 0 && code != 204 && !server_down)
        emit("", "server", {},
             "the server refused: HTTP " + std::to_string(code) + " " +
                 (body.is_object() ? body.value("error", "") : ""));
      server_down = code != 204;
      nap(o.poll_s, stop);
    }
    return finished;
  }
};

RobotTerminal::RobotTerminal(TerminalOptions options, std::function<void(const TerminalEvent&)> on_event) {
  validate_terminal_options(options);
  impl_ = std::make_unique<Impl>(std::move(options), std::move(on_event));
}

RobotTerminal::~RobotTerminal() = default;

void RobotTerminal::connect_arm() { impl_->connect_arm(); }

int RobotTerminal::run(const std::atomic<bool>& stop) { return impl_->run(stop); }

const FirmwareEmulator* RobotTerminal::emulator() const { return impl_->emulator.get(); }

}  // namespace aisketch
