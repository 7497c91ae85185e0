#include "apps/commands/calibrate_command.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/test_card.hpp"
#include "apps/pipeline/user_profile.hpp"
#include "core/input_error.hpp"
#include "io/json_fields.hpp"
#include "kinematics/paper_plane.hpp"
#include "kinematics/robot_profile.hpp"
#include "robot/firmware/firmware_emulator.hpp"
#include "robot/gcode/gcode_lines.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch {

namespace {

using nlohmann::json;

struct CalibrateArgs {
  std::string port = "emulator", robot = kDefaultRobot, out;
  int points = 3, rows = 5, row = -1;  // row: the answer to the card's question (1-based, 0: none), -1: ask
  double margin_mm = 1.0, emulator_speed = 1.0;
  std::string emulator_hand;  // "x,y,z;x,y,z;…"
  bool skip_plane = false, skip_card = false, json = false, quiet = false;
};

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[16];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d", std::gmtime(&t));
  return buf;
}

std::vector<Vec3> parse_points(const std::string& text) {
  std::vector<Vec3> pts;
  std::stringstream all(text);
  for (std::string item; std::getline(all, item, ';');) {
    std::stringstream one(item);
    double v[3];
    char c1 = 0, c2 = 0;
    if (!(one >> v[0] >> c1 >> v[1] >> c2 >> v[2]) || c1 != ',' || c2 != ',')
      throw InputError("--emulator-hand: '" + item + "' is not x,y,z");
    pts.emplace_back(v[0], v[1], v[2]);
  }
  return pts;
}

// One answer from the user (stdin); InputError when there is none.
std::string ask(const std::string& prompt, const CalibrateArgs& a) {
  if (!a.quiet) std::cerr << prompt << std::flush;
  std::string line;
  if (!std::getline(std::cin, line))
    throw InputError("calibration cancelled: no answer on standard input to \"" + prompt.substr(0, prompt.find('\n')) +
                     "\"");
  return line;
}

std::string where(const Vec3& p) {
  return "x " + compact_number(p.x(), 1) + ", y " + compact_number(p.y(), 1) + ", z " + compact_number(p.z(), 1) +
         " mm";
}

// The motors released, the user puts the pen on each spot; the encoders say where it is.
PaperPlaneFit measure_plane(UarmDriver& arm, const RobotProfile& profile, const CalibrateArgs& a, json& record) {
  const std::vector<Vec3> spots = plane_probe_points(profile.paper, a.points);
  if (!a.quiet) std::cerr << "Paper plane: the motors let go now. Hold the arm.\n";
  arm.command("M2019");
  std::vector<Vec3> touched;
  for (std::size_t k = 0; k < spots.size(); ++k) {
    ask("  " + std::to_string(k + 1) + "/" + std::to_string(spots.size()) + ": guide the pen tip onto the paper near " +
            where(spots[k]) + ", let it rest there, then press Enter ",
        a);
    touched.push_back(arm.position());
    if (!a.quiet) std::cerr << "     read " << where(touched.back()) << "\n";
  }
  // The board counts its steps from the encoders again, where the hand left the arm.
  arm.command("M17");
  PaperPlaneFit fit;
  try {
    fit = fit_paper_plane(touched, profile.paper);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("paper plane: ") + e.what());
  }
  json pts = json::array();
  for (const Vec3& p : touched) pts.push_back({p.x(), p.y(), p.z()});
  record["plane"] = {{"touched_mm", pts},
                     {"z_mm", fit.z_mm},
                     {"slope_x", fit.slope_x},
                     {"slope_y", fit.slope_y},
                     {"max_residual_mm", fit.max_residual_mm},
                     {"tilt_deg", fit.tilt_deg}};
  // Off the paper before anything moves sideways, then home, where every drawing's timeline starts
  // (the driver paces its lines by it).
  const Vec3 up = touched.back() + Vec3(0, 0, profile.pen_lift_mm + 5.0);
  auto g1 = [](const Vec3& p, int f) {
    return "G1 X" + compact_number(p.x(), 2) + " Y" + compact_number(p.y(), 2) + " Z" + compact_number(p.z(), 2) +
           " F" + std::to_string(f);
  };
  arm.command(g1(up, 20));
  arm.command(g1(Vec3(profile.home_mm.x(), profile.home_mm.y(), std::max(up.z(), profile.home_mm.z())), 50));
  arm.command(g1(profile.home_mm, 50));
  return fit;
}

// The test card: drawn once, the user names the fastest clean row; its speed and acceleration go into
// the user's profile (source calibration). board: what the board's EEPROM holds, after the card.
std::optional<TestCardRow> draw_test_card(UarmDriver& arm, const RobotProfile& profile, const CalibrateArgs& a,
                                          double& board, json& record, json& profile_json) {
  std::optional<TestCardRow> picked;
  const std::vector<TestCardRow> rows = test_card_rows(a.rows);
  std::string gcode;
  double board_after_card = board;
  try {
    gcode = test_card_gcode(profile, rows, &board_after_card);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("test card: ") + e.what());
  }
  if (!a.quiet) {
    std::cerr << "Test card: " << rows.size() << " rows, from the paper's far edge:\n";
    for (std::size_t k = 0; k < rows.size(); ++k)
      std::cerr << "  row " << k + 1 << ": " << compact_number(rows[k].draw_speed_mm_s, 0) << " mm/s, G0 acceleration A"
                << compact_number(rows[k].g0_accel, 1) << "\n";
  }
  RobotProfile card_profile = profile;
  card_profile.firmware_settings.board_g0_accel = board;
  const GcodeProgram program = GcodeProgram::parse(gcode, card_profile);
  const StreamResult r = arm.stream(program, 0, false);
  if (!r.completed) throw InputError("test card: the drawing stopped: " + r.error);
  board = board_after_card;
  json rows_json = json::array();
  for (const TestCardRow& row : rows)
    rows_json.push_back({{"draw_speed_mm_s", row.draw_speed_mm_s}, {"g0_accel", row.g0_accel}});
  record["card"] = {{"rows", rows_json}};
  if (r.end_offset_mm) record["card"]["end_offset_mm"] = *r.end_offset_mm;
  if (r.lost_steps() && !a.quiet)
    std::cerr << "  the arm ended " << compact_number(*r.end_offset_mm, 1)
              << " mm off target: it lost steps on the card; pick a slower row\n";
  int row = a.row;
  while (row < 0) {
    const std::string answer =
        ask("Which is the fastest row whose lines are straight and whose circles close cleanly? [1-" +
                std::to_string(rows.size()) + ", 0 if none] ",
            a);
    try {
      const int n = std::stoi(answer);
      if (n >= 0 && n <= int(rows.size())) row = n;
    } catch (const std::exception&) {
    }
  }
  if (row > int(rows.size()))
    throw InputError("--row " + std::to_string(row) + ": the card has " + std::to_string(rows.size()) + " rows");
  record["card"]["picked"] = row;
  if (row > 0) {
    picked = rows[std::size_t(row - 1)];
    const std::string ref = "aisketch calibrate test card row " + std::to_string(row) + " of " +
                            std::to_string(rows.size()) + ", " + today();
    profile_json["motion"]["draw_speed_mm_s"] = {{"value", picked->draw_speed_mm_s}, {"source", "calibration: " + ref}};
    profile_json["firmware_settings"]["g0_accel"] = {
        {"value", picked->g0_accel}, {"source", "calibration"}, {"reference", ref}};
  } else if (!a.quiet) {
    std::cerr << "  no row was clean: the profile keeps its speed and acceleration; check the pen holder and the "
                 "paper, then calibrate again\n";
  }
  return picked;
}

int run_calibrate(const CalibrateArgs& a) {
  const std::string base_path = resolve_robot_profile(a.robot);
  const RobotProfile base = load_robot_profile(base_path);
  if (base.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    throw InputError("calibrate drives firmware 4.x arms; the profile's dialect is " +
                     gcode_dialect_name(base.gcode.dialect));
  const std::string out = a.out.empty() ? default_user_profile_path() : a.out;
  check_user_profile_path(out);  // before the arm moves
  json profile_json = read_json_file(base_path);
  RobotProfile profile = base;

  std::unique_ptr<FirmwareEmulator> emulator;
  std::string device = a.port;
  DriverOptions d;
  if (a.port == "emulator") {
    EmulatorOptions o;
    o.time_scale = 1.0 / a.emulator_speed;
    // The simulated hand: the spots the user is asked for, on the profile's paper, unless scripted.
    o.hand = a.emulator_hand.empty() ? plane_probe_points(base.paper, a.points) : parse_points(a.emulator_hand);
    emulator = std::make_unique<FirmwareEmulator>(base, o);
    device = emulator->device();
    d.time_scale = o.time_scale;
  }
  std::unique_ptr<UarmDriver> arm;
  try {
    arm = std::make_unique<UarmDriver>(device, base, d);
    arm->wait_ready();
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  json record = {{"date", today()}, {"port", a.port}, {"from_profile", base_path}};

  if (!a.skip_plane) {
    const PaperPlaneFit fit = measure_plane(*arm, base, a, record);
    const double clearance = fit.max_residual_mm + a.margin_mm;
    if (clearance > base.pen_lift_mm / 2) {
      throw InputError(
          "paper plane: the touched spots lie up to " + compact_number(fit.max_residual_mm, 2) +
          " mm off one plane; flatten the paper (or raise pen.lift_mm in the profile), then calibrate again");
    }
    profile_json["paper"]["z_mm"] = fit.z_mm;
    profile_json["paper"]["slope_x"] = fit.slope_x;
    profile_json["paper"]["slope_y"] = fit.slope_y;
    profile_json["pen"]["clearance_mm"] = clearance;
    profile.paper.z_mm = fit.z_mm, profile.paper.slope_x = fit.slope_x, profile.paper.slope_y = fit.slope_y;
    profile.pen_clearance_mm = clearance;
    if (!a.quiet) {
      std::cerr << "  plane: z " << compact_number(fit.z_mm, 2) << " mm at the paper's centre, tilted "
                << compact_number(fit.tilt_deg, 2) << " degrees; residual " << compact_number(fit.max_residual_mm, 2)
                << " mm, so the pen crosses " << compact_number(clearance, 2) << " mm above the paper\n";
    }
  }

  double board = base.firmware_settings.board_g0_accel_or_fresh();
  const std::optional<TestCardRow> picked =
      a.skip_card ? std::nullopt : draw_test_card(*arm, profile, a, board, record, profile_json);
  // The one setting save: the board holds the profile's G0 acceleration from now on.
  const double g0 = picked ? picked->g0_accel : base.firmware_settings.g0_accel.value;
  if (board != g0) arm->command("M204 A" + compact_number(g0, 2));
  profile_json["firmware_settings"]["board_g0_accel"] = g0;
  profile_json["name"] = base.name + " (calibrated " + today() + ")";
  profile_json["calibration"] = record;
  write_user_profile(profile_json, out);
  const RobotProfile written = load_robot_profile(out);

  json summary = {
      {"profile", out},
      {"paper", {{"z_mm", written.paper.z_mm}, {"slope_x", written.paper.slope_x}, {"slope_y", written.paper.slope_y}}},
      {"pen_clearance_mm", written.pen_clearance_mm},
      {"draw_speed_mm_s", written.motion.draw_speed_mm_s.value},
      {"g0_accel", written.firmware_settings.g0_accel.value},
      {"board_g0_accel", g0},
      {"calibration", record}};
  if (emulator)
    summary["emulator"] = {{"setting_saves", emulator->stats().setting_saves},
                           {"g0_accel", emulator->stats().g0_accel}};
  if (a.json)
    std::cout << summary.dump(2) << std::endl;
  else
    std::cout << "profile written: " << out << "\n  use it with --robot " << out << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_calibrate_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<CalibrateArgs>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Measure your arm, pen and paper (paper plane, test card) and write your own robot profile");
  cmd->add_option("--port", a->port, "Serial device (/dev/ttyACM0) or 'emulator'")->capture_default_str();
  cmd->add_option("--robot", a->robot, "The profile to start from")->capture_default_str();
  cmd->add_option("-o,--out", a->out,
                  "Where to write your profile (default: ~/.config/aisketch/robots/my_arm.json); never a shipped one");
  cmd->add_option("--points", a->points, "Spots touched on the paper for its plane")
      ->check(CLI::Range(3, 4))
      ->capture_default_str();
  cmd->add_option("--margin", a->margin_mm, "Pen-up clearance above the plane's residual (mm)")
      ->check(CLI::Range(0.2, 5.0))
      ->capture_default_str();
  cmd->add_option("--rows", a->rows, "Rows of the test card")->check(CLI::Range(2, 8))->capture_default_str();
  cmd->add_option("--row", a->row, "The fastest clean row (1-based; 0: none), instead of being asked")
      ->check(CLI::Range(0, 8));
  cmd->add_flag("--skip-plane", a->skip_plane, "Keep the profile's paper plane");
  cmd->add_flag("--skip-card", a->skip_card, "Do not draw the test card (keep the profile's speed and acceleration)");
  cmd->add_option("--emulator-speed", a->emulator_speed,
                  "With --port emulator: run this many times faster than the arm")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  cmd->add_option("--emulator-hand", a->emulator_hand,
                  "With --port emulator: where the simulated hand puts the pen, 'x,y,z;x,y,z;…' (mm)");
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  cmd->add_flag("-q,--quiet", a->quiet, "No prompts or progress on stderr (answers still come from stdin)");
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_calibrate(*a); }); });
}

}  // namespace aisketch
