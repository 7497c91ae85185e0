#include "apps/commands/terminal_command.hpp"

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/station/robot_terminal.hpp"
#include "apps/station/secrets.hpp"
#include "apps/commands/stop_signal.hpp"

namespace aisketch {

namespace {

struct TerminalArgs {
  TerminalOptions options;
  std::string token_file;
  bool json = false, quiet = false;
};

// One line per job event on stdout with --json; a progress bar on stderr otherwise.
std::function<void(const TerminalEvent&)> terminal_printer(bool json, bool quiet) {
  auto shown = std::make_shared<int>(-1);
  return [json, quiet, shown](const TerminalEvent& e) {
    if (e.what == "progress") {
      if (quiet || json) return;
      const int percent = int(100 * e.progress.lines_done / std::max<std::size_t>(1, e.progress.lines_total));
      if (percent == *shown) return;
      *shown = percent;
      const int filled = percent * 30 / 100;
      std::cerr << "\r" << e.job << " [" << std::string(std::size_t(filled), '#')
                << std::string(std::size_t(30 - filled), '.') << "] " << percent << "%, about " << int(e.progress.eta_s)
                << " s left   " << std::flush;
      return;
    }
    *shown = -1;
    if (json) {
      std::cout << nlohmann::json{{"event", e.what},
                                  {"job", e.job},
                                  {"lines_done", e.progress.lines_done},
                                  {"lines_total", e.progress.lines_total},
                                  {"message", e.message}}
                       .dump()
                << std::endl;
      return;
    }
    if (quiet && e.what != "failed") return;
    std::cerr << "\n" << (e.job.empty() ? "" : e.job + ": ") << e.what;
    if (e.what == "resume")
      std::cerr << " at line " << e.progress.lines_done << " of " << e.progress.lines_total << " (pen lifted first)";
    if (!e.message.empty()) std::cerr << ": " << e.message;
    std::cerr << std::endl;
  };
}

int run_terminal(const TerminalArgs& a) {
  std::atomic<bool>& stop = stop_requested_on_signal();
  TerminalOptions options = a.options;
  options.token = read_token(a.token_file.empty() ? terminal_token_file_for(default_station_db()) : a.token_file);
  RobotTerminal terminal(options, terminal_printer(a.json, a.quiet));
  if (!a.quiet)
    std::cerr << "terminal '" << a.options.name << "' serving " << a.options.server << " on " << a.options.port
              << std::endl;
  const int jobs = terminal.run(stop);
  if (!a.quiet) std::cerr << "terminal stopped after " << jobs << " job(s)" << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_terminal_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<TerminalArgs>();
  CLI::App* cmd =
      app.add_subcommand("terminal", "Robot terminal: take chosen jobs from a station server and draw them on the arm");
  TerminalOptions& o = a->options;
  cmd->add_option("--server", o.server, "Station server URL")->capture_default_str();
  cmd->add_option("--port", o.port, "Serial device of the arm (/dev/ttyACM0) or 'emulator'")->capture_default_str();
  cmd->add_option("--name", o.name, "This terminal's name; a returning terminal resumes its job by it")
      ->capture_default_str();
  cmd->add_option("--profile", o.profile, "Robot profile of the arm")->capture_default_str();
  cmd->add_option("--emulator-speed", o.emulator_speed, "With --port emulator: run this many times faster than the arm")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  cmd->add_option("--poll", o.poll_s, "Seconds between asks for work")
      ->check(CLI::Range(0.05, 60.0))
      ->capture_default_str();
  cmd->add_option("--window", o.driver.window, "G-code lines sent ahead of the arm at most (the firmware queues 20)")
      ->check(CLI::Range(1, 19))
      ->capture_default_str();
  cmd->add_option("--timeout", o.driver.reply_timeout_s, "Seconds of silence from the arm before giving up")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--reconnects", o.reconnects, "Times a lost arm link is retried per job")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option(
      "--token-file", a->token_file,
      "File holding the station's terminal token (default: the one serve creates beside its default database)");
  cmd->add_option("--state", o.state_file,
                  "File keeping the job's last acknowledged line, for an exact resume after a crash");
  cmd->add_option("--jobs", o.max_jobs, "Stop after this many jobs (-1: until interrupted)")->capture_default_str();
  cmd->add_flag("--json", a->json, "One JSON line per job event on stdout");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_terminal(*a); }); });
}

}  // namespace aisketch
