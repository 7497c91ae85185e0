#include "apps/commands/send_command.hpp"

#include <algorithm>
#include <csignal>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "robot/gcode/gcode_lines.hpp"
#include "robot/gcode/gcode_precheck.hpp"
#include "robot/firmware/firmware_emulator.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch {

namespace {

StreamControl* g_control = nullptr;
extern "C" void on_interrupt(int) {
  if (g_control) g_control->abort = true;
}

struct SendArgs {
  std::string file, port = "emulator", robot = kDefaultRobot;
  int window = DriverOptions{}.window, reconnects = 3;
  double timeout_s = 30, emulator_speed = 1.0;
  bool json = false, quiet = false;
};

// The whole file, parsed and checked as firmware 4.10 will take it, before the arm moves.
GcodeProgram read_checked_program(const std::string& file, const RobotProfile& profile) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read '" + file + "'");
  check_file_bytes(file, kInputLimits.max_file_bytes);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.find('\0') != std::string::npos) throw InputError("'" + file + "' is not a text file (it holds NUL bytes)");
  const auto lines = std::size_t(std::count(text.begin(), text.end(), '\n'));
  if (lines > kInputLimits.max_gcode_lines)
    throw LimitError("'" + file + "': " + limit_exceeded("lines", lines, kInputLimits.max_gcode_lines).what());
  GcodeProgram program;
  try {
    // Before the firmware model runs: it takes about a microsecond per piece, three times over.
    const std::size_t pieces = count_firmware_pieces(text, profile.home_mm);
    if (pieces > kInputLimits.max_firmware_pieces)
      throw LimitError("'" + file + "': " +
                       limit_exceeded("planner pieces the firmware would cut the moves into", pieces,
                                      kInputLimits.max_firmware_pieces)
                           .what());
    program = GcodeProgram::parse(text, profile);
  } catch (const std::invalid_argument& e) {
    throw InputError("'" + file + "': " + e.what());
  }
  if (program.lines.empty()) throw InputError("'" + file + "' has no G-code commands");
  if (const auto refusal = precheck_program(program, profile)) {
    const std::string why = "'" + file + "': the arm would refuse " + refusal->describe(program) + "; nothing was sent";
    if (refusal->out_of_reach()) throw LimitError(why);
    throw InputError(why);
  }
  return program;
}

int run_send(const SendArgs& a) {
  const RobotProfile profile = load_robot_profile(resolve_robot_profile(a.robot));
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    throw InputError("send streams firmware 4.x G-code; the profile's dialect is " +
                     gcode_dialect_name(profile.gcode.dialect));
  const GcodeProgram program = read_checked_program(a.file, profile);

  std::unique_ptr<FirmwareEmulator> emulator;
  std::string device = a.port;
  if (a.port == "emulator") {
    EmulatorOptions o;
    o.time_scale = 1.0 / a.emulator_speed;
    emulator = std::make_unique<FirmwareEmulator>(profile, o);
    device = emulator->device();
  }
  DriverOptions d;
  d.window = a.window;
  if (emulator) d.time_scale = 1.0 / a.emulator_speed;
  d.reply_timeout_s = a.timeout_s;
  StreamControl control;
  g_control = &control;
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  int shown = -1;
  auto bar = [&](const StreamProgress& p) {
    if (a.quiet) return;
    const int percent = int(100 * p.lines_done / std::max<std::size_t>(1, p.lines_total));
    if (percent == shown) return;
    shown = percent;
    const int width = 30, filled = int(width * double(p.lines_done) / double(std::max<std::size_t>(1, p.lines_total)));
    std::cerr << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(width - filled), '.') << "] "
              << p.lines_done << "/" << p.lines_total << " lines, about " << int(p.eta_s) << " s left   " << std::flush;
  };
  StreamResult r;
  std::size_t from = 0;
  for (int attempt = 0;; ++attempt) {
    try {
      UarmDriver driver(device, profile, d);
      driver.wait_ready();
      r = driver.stream(program, from, from > 0, &control, bar);
    } catch (const std::runtime_error& e) {
      if (attempt == 0 && from == 0) throw InputError(e.what());
      r.error = e.what();
      r.disconnected = true;
    }
    if (!r.disconnected || attempt >= a.reconnects) break;
    from = std::max(from, r.next_line);
    if (!a.quiet) std::cerr << "\nconnection lost (" << r.error << "); reconnecting to resume at line " << from << "\n";
    if (emulator) device = emulator->reconnect();
    std::this_thread::sleep_for(std::chrono::seconds(emulator ? 0 : 2));
  }
  g_control = nullptr;
  if (!a.quiet) std::cerr << "\n";
  nlohmann::json report = {{"file", a.file},
                           {"port", a.port},
                           {"completed", r.completed},
                           {"aborted", r.aborted},
                           {"lines", program.lines.size()},
                           {"next_line", r.next_line},
                           {"error", r.error},
                           {"predicted_s", program.done_s.empty() ? 0.0 : program.done_s.back()}};
  if (r.end_offset_mm) {
    report["end_offset_mm"] = *r.end_offset_mm;
    report["lost_steps"] = r.lost_steps();
  }
  if (r.lost_steps() && !a.quiet) {
    std::cerr << "warning: the arm's encoders put it " << compact_number(*r.end_offset_mm, 1)
              << " mm from where the drawing ended: it lost steps (the board does not notice). Lower the accelerations "
                 "(aisketch calibrate), "
                 "then power the arm off and on, or send M17, before the next drawing\n";
  }
  if (emulator) {
    // What the emulated board saw, in the arm's seconds: the share of the drawing it stood still
    // between blocks for want of input is the driver's figure of merit.
    const EmulatorStats st = emulator->stats();
    report["emulator"] = {{"moving_s", st.moving_s},
                          {"starved_s", st.starved_s},
                          {"starved_share", st.moving_s > 0 ? st.starved_s / (st.moving_s + st.starved_s) : 0.0},
                          {"bytes_lost", st.bytes_lost},
                          {"busy_replies", st.busy_replies},
                          {"blocks", st.blocks},
                          {"setting_saves", st.setting_saves},
                          {"g0_accel", st.g0_accel}};
  }
  if (a.json) std::cout << report.dump(2) << std::endl;
  if (r.completed) {
    if (!a.json) std::cout << "drawing sent: " << program.lines.size() << " lines acknowledged" << std::endl;
    return exit_code::ok;
  }
  if (r.aborted) {
    std::cerr << "aborted at line " << r.next_line << " of " << program.lines.size() << "; pen lifted and arm at home"
              << std::endl;
    return exit_code::interrupted;
  }
  std::cerr << "error: " << r.error << " (resume from line index " << r.next_line << ")" << std::endl;
  // The arm refused a line it had been checked to take (a fault on the wire or the board), or the
  // connection was lost for good.
  return r.refusal.empty() ? exit_code::failure : exit_code::outside_limits;
}

}  // namespace

void add_send_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<SendArgs>();
  CLI::App* cmd = app.add_subcommand("send", "Stream a firmware 4.x G-code file to the arm (or the built-in emulator)");
  cmd->add_option("FILE", a->file, "G-code written by plan or draw")->required();
  cmd->add_option("--port", a->port, "Serial device (/dev/ttyACM0) or 'emulator'")->capture_default_str();
  cmd->add_option("--robot", a->robot, "Robot profile")->capture_default_str();
  cmd->add_option("--window", a->window,
                  "Lines sent ahead of the arm at most (the firmware queues 20; the 128-byte receive buffer usually "
                  "binds first)")
      ->check(CLI::Range(1, 19))
      ->capture_default_str();
  cmd->add_option("--timeout", a->timeout_s, "Seconds of silence past the drawing's predicted end before giving up")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--reconnects", a->reconnects, "Times a lost connection is retried")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--emulator-speed", a->emulator_speed,
                  "With --port emulator: run this many times faster than the arm")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress bar");
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_send(*a); }); });
}

}  // namespace aisketch
