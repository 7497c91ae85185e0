#include "apps/commands/serve_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/station/robot_terminal.hpp"
#include "apps/station/secrets.hpp"
#include "apps/station/station_server.hpp"
#include "apps/commands/stop_signal.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace {

struct ServeArgs {
  StationOptions station;
  std::string token_file;
  std::string terminal = "none", profile = kDefaultRobot;
  std::string deprecated_robot;  // `--robot`, the old spelling of --terminal (one release)
  std::vector<std::string> settings;
  double emulator_speed = 1.0;
  bool json = false, quiet = false;
};

int run_serve(ServeArgs a) {
  if (!a.deprecated_robot.empty()) {
    if (a.terminal != "none" && a.terminal != a.deprecated_robot)
      throw InputError("--robot is the old spelling of --terminal; give one of them, not both ('" + a.deprecated_robot +
                       "' and '" + a.terminal + "')");
    std::cerr << "warning: serve --robot is deprecated and goes in the next release; use --terminal "
              << a.deprecated_robot << " (--robot means a robot profile everywhere else; serve's profile is --profile)"
              << std::endl;
    a.terminal = a.deprecated_robot;
  }
  std::atomic<bool>& stop = stop_requested_on_signal();
  StationOptions& s = a.station;
  if (s.db.empty()) s.db = default_station_db();
  if (a.token_file.empty()) a.token_file = terminal_token_file_for(s.db);
  {
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::path(a.token_file).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder, ec);
  }
  s.terminal_token = read_or_create_token(a.token_file);
  if (s.web_dir.empty()) s.web_dir = web_dir();
  s.candidates.plan.robot = a.profile;
  for (const std::string& kv : a.settings) apply_setting(s.candidates.plan, kv);
  if (!a.quiet) std::cerr << "loading the station (database " << s.db << ")" << std::endl;
  StationServer server(s);
  const int port = server.bind();
  const std::string url = "http://" + s.host + ":" + std::to_string(port);
  std::thread http([&] { server.run(); });

  std::unique_ptr<RobotTerminal> terminal;
  std::thread robot;
  std::atomic<bool> robot_stop{false};
  if (a.terminal != "none") {
    TerminalOptions t;
    t.server = "http://127.0.0.1:" + std::to_string(port);
    if (s.host != "127.0.0.1" && s.host != "0.0.0.0" && s.host != "localhost") t.server = url;
    t.name = "local";
    t.port = a.terminal;
    t.profile = a.profile;
    t.emulator_speed = a.emulator_speed;
    t.token = s.terminal_token;
    t.poll_s = 0.25;
    try {
      terminal = std::make_unique<RobotTerminal>(t, [q = a.quiet](const TerminalEvent& e) {
        if (!q && e.what != "progress")
          std::cerr << "robot: " << (e.job.empty() ? "" : e.job + " ") << e.what
                    << (e.message.empty() ? "" : ": " + e.message) << std::endl;
      });
      terminal->connect_arm();
    } catch (...) {
      server.stop();
      http.join();
      throw;
    }
    robot = std::thread([&] {
      try {
        terminal->run(robot_stop);
      } catch (const std::exception& e) {
        std::cerr << "error: the in-process robot stopped: " << e.what() << std::endl;
      }
    });
  }
  if (a.json)
    std::cout << nlohmann::json{{"url", url},
                                {"port", port},
                                {"db", s.db},
                                {"terminal", a.terminal},
                                {"terminal_token_file", a.token_file}}
                     .dump()
              << std::endl;
  if (!a.quiet)
    std::cerr << "AiSketch station on " << url << "/ (terminal: " << a.terminal << "); terminals need the token in "
              << a.token_file << "; photos kept " << s.keep_photos_h << " h; Ctrl-C stops" << std::endl;
  while (!stop) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!a.quiet) std::cerr << "stopping" << std::endl;
  robot_stop = true;
  if (robot.joinable()) robot.join();
  server.stop();
  http.join();
  return exit_code::ok;
}

}  // namespace

void add_serve_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<ServeArgs>();
  CLI::App* cmd =
      app.add_subcommand("serve", "Drawing station: web page and API to upload a photo, pick a portrait and draw it");
  StationOptions& s = a->station;
  cmd->add_option("--host", s.host, "Address to listen on (0.0.0.0 for the whole network)")->capture_default_str();
  cmd->add_option("--port", s.port, "HTTP port (0: any free one, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--db", s.db, "SQLite job database (default: DATA/station/jobs.db)");
  cmd->add_option("--web", s.web_dir,
                  "Folder of the page (index.html, app.js, style.css; default: the source tree's web/)");
  cmd->add_option("--terminal-token-file", a->token_file,
                  "Secret robot terminals must present (created, mode 0600, when missing; default: DB.terminal-token)");
  cmd->add_option("--keep-photos", s.keep_photos_h,
                  "Hours a photo (and an ended job's sketches) is kept before deletion")
      ->check(CLI::Range(0.0001, 8760.0))
      ->capture_default_str();
  cmd->add_option("--uploads", s.max_concurrent_uploads, "Photos checked at once; more get HTTP 429")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--jobs-per-minute", s.max_jobs_per_minute,
                  "New jobs per client address per minute; more get HTTP 429")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--candidates", s.candidates.portrait.alternatives, "Portraits offered per photo, one style each")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  cmd->add_option("--request-timeout", s.request_timeout_s,
                  "Seconds a client may take to send a request (the first one on a new connection included) or read a "
                  "reply; a slow client holds a thread no longer")
      ->check(CLI::Range(1, 600))
      ->capture_default_str();
  cmd->add_option("--workers", s.workers, "Threads synthesizing and planning candidates")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  cmd->add_option("--terminal", a->terminal,
                  "Run a robot terminal in-process on 'emulator' or a serial device, or 'none' (external terminals)")
      ->capture_default_str();
  cmd->add_option("--robot", a->deprecated_robot, "Deprecated spelling of --terminal (goes in the next release)")
      ->group("Deprecated");
  cmd->add_option("--profile", a->profile, "Robot profile the candidates are planned for")->capture_default_str();
  cmd->add_option("--emulator-speed", a->emulator_speed,
                  "With --terminal emulator: run this many times faster than the arm")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  cmd->add_option("--set", a->settings, "Planner setting key=value (as for plan --set), repeatable");
  cmd->add_option("--time-budget", s.candidates.plan.time_budget_s,
                  "Seconds each portrait may take on the arm unless the user chooses: the least important strokes are "
                  "dropped until it fits (0: full detail)")
      ->check(CLI::Range(0.0, 86400.0))
      ->capture_default_str();
  cmd->add_option("--time-budget-choices", s.time_budget_choices,
                  "Drawing times the page offers (s), besides full detail")
      ->delimiter(',')
      ->check(CLI::Range(kMinTimeBudgetS, kMaxTimeBudgetS))
      ->capture_default_str();
  cmd->add_option("--landmarks-model", s.candidates.portrait.landmarks_model, "dlib 68-landmark model")
      ->capture_default_str();
  // The workers share one portrait pipeline (apps/station/portrait_queue.hpp), so the station synthesizes as `draw` does.
  cmd->add_option("--synth-scale", s.candidates.portrait.synth_scale,
                  "adain: enlarge photos by this for synthesis (finer lines; time grows with its square)")
      ->check(CLI::Range(0.25, 4.0))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Print the bound address as one JSON line on stdout");
  cmd->add_flag("-q,--quiet", a->quiet, "No log on stderr");
  s.candidates.portrait.alternatives = 3;
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_serve(*a); }); });
}

}  // namespace aisketch
