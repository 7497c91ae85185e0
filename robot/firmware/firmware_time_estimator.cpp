#include "robot/firmware/firmware_time_estimator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_interpreter.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/grbl_planner.hpp"

namespace aisketch {

namespace {

// Two clocks, as on the board: the stepper's (when the blocks executed so far end) and the main
// loop's (when it has parsed and planned what it has). With an infinite CPU the main loop never
// waits, the ring stays full, and each block runs with exactly the 16 blocks behind it as look-ahead.
class FirmwareRun {
 public:
  FirmwareRun(const RobotProfile& profile, const FirmwareModel& model)
      : model_(model),
        setup_(firmware_setup(profile)),
        cell_(profile),
        interpreter_(profile, model.start_mm.value_or(profile.home_mm), model.g0_accel.value_or(setup_.board_g0_accel)),
        planner_(GrblPlanner::Settings{setup_.junction_deviation, {1e5, 1e5, 1e5}, firmware::kStepsPerUnit},
                 [this](const ExecutedBlock& b) { on_executed(b); }) {}

  void run(const std::string& text) {
    std::istringstream in(text);
    std::string raw;
    int line_no = 0;
    while (std::getline(in, raw)) {
      for (auto* v : {&line_time_, &line_peak_, &line_tool_, &line_joint_}) v->push_back(0.0);
      one_line(raw, ++line_no);
      est_.ready_s.push_back(std::max(main_clock_, stepper_clock_));
    }
    drain();
    if (main_clock_ > stepper_clock_) {
      est_.idle_s += main_clock_ - stepper_clock_;
      stepper_clock_ = main_clock_;
    }
    finish();
  }

  FirmwareEstimate result() { return std::move(est_); }

 private:
  void one_line(const std::string& raw, int line_no) {
    const double z_from = cell_.height_above_paper(interpreter_.tool_mm());
    const FirmwareLine line = interpreter_.interpret(raw, line_no);
    if (line.kind == FirmwareLine::Kind::Setting && line.body.rfind("$11=", 0) == 0)
      planner_.set_junction_deviation(interpreter_.junction_deviation());
    if (line.saves_settings && !line.error) count_save(line);
    if (line.kind != FirmwareLine::Kind::Command && line.kind != FirmwareLine::Kind::Async) return;
    if (int(line.body.size()) >= FirmwareLimits::kCommandSlot) ++est_.long_lines;
    main_clock_ += model_.cpu.line_s;
    est_.cpu_busy_s += model_.cpu.line_s;
    if (line.error) est_.errors.push_back(*line.error);
    if (line.sync) {
      sync();
      main_clock_ += line.dwell_s;
    }
    for (const FirmwarePiece& p : line.pieces) {
      if (planner_.full()) {
        cycle_start();
        execute_oldest(Reason::Full);
      }
      piece();
      planner_.add(p.steps, p.feed, p.accel, line_no, p.tool_mm);
    }
    if (line.mode >= 0 && !line.error)
      motion_lines_.push_back({line_no, z_from, cell_.height_above_paper(interpreter_.tool_mm())});
    if (model_.window > 0 && line.kind == FirmwareLine::Kind::Command && ++in_window_ == model_.window) {
      // The "ok"s come only once the arm is idle: the host's next batch waits for the arm to stop.
      sync();
      in_window_ = 0;
    }
  }

  // A setting save: its EEPROM bytes, each of which the main loop waits for (with the CPU model).
  void count_save(const FirmwareLine& line) {
    BoardWear& w = est_.board_wear;
    ++w.setting_saves;
    w.eeprom_byte_writes += line.eeprom_bytes;
    if (!motion_lines_.empty()) ++w.saves_after_first_move;
    if (line.m204_accel) {
      const double a = *line.m204_accel;
      w.m204_min = w.m204_count == 0 ? a : std::min(w.m204_min, a);
      w.m204_max = w.m204_count == 0 ? a : std::max(w.m204_max, a);
      ++w.m204_count;
      if (a < 0.0 || a > FirmwareSettings::kDocumentedMaxG0Accel) ++w.m204_outside_documented;
    }
    if (model_.cpu.line_s > 0) {
      const double wait = line.eeprom_bytes * FirmwareLimits::kEepromByteS;
      main_clock_ += wait;
      est_.cpu_busy_s += wait;
    }
  }

  struct MotionLine {
    int line_no;
    double z_from, z_to;  // the tool's height above the paper's plane (mm) before and after
  };
  enum class Reason { Full, Due, Drain };

  void execute_oldest(Reason r) {
    reason_ = r;
    planner_.execute_oldest();
  }

  void on_executed(const ExecutedBlock& b) {
    const double start = stepper_clock_;
    stepper_clock_ += b.seconds;
    est_.motion_s += b.seconds;
    ++est_.blocks;
    if (reason_ == Reason::Full && start > main_clock_) main_clock_ = start;  // the main loop waited for this slot
    if (reason_ == Reason::Due) ++est_.blocks_on_short_lookahead;
    if (model_.record_blocks)
      est_.blocks_run.push_back({b.block.tag, start, b.seconds, b.block.length, b.block.entry_sqr, b.exit_speed,
                                 b.block.nominal_sqr, b.block.accel, b.block.from_steps, b.block.to_steps});
    if (b.block.tag >= 1 && std::size_t(b.block.tag) <= line_time_.size()) {
      const std::size_t k = std::size_t(b.block.tag - 1);
      line_time_[k] += b.seconds;
      // Top joint speed per line, and the line's tool travel per joint travel over all its blocks (one
      // block's ratio is noisy: its steps are truncated, so a tiny block can lag its piece or catch up).
      line_peak_[k] = std::max(line_peak_[k], b.top_speed / 60.0);
      line_tool_[k] += b.block.tool_mm;
      line_joint_[k] += b.block.length;
    }
  }

  // The main loop spends its CPU time on a piece; blocks the stepper reaches meanwhile run on the plan
  // they have; a stepper that runs dry stops until the next cycle start (a full ring or a drain).
  void piece() {
    main_clock_ += model_.cpu.piece_s;
    est_.cpu_busy_s += model_.cpu.piece_s;
    while (!planner_.empty() && running_ && stepper_clock_ < main_clock_) execute_oldest(Reason::Due);
    if (planner_.empty() && running_ && stepper_clock_ < main_clock_) running_ = false;
  }

  void cycle_start() {
    if (running_) return;
    if (stepper_clock_ < main_clock_) {
      est_.idle_s += main_clock_ - stepper_clock_;
      stepper_clock_ = main_clock_;
    }
    running_ = true;
  }

  void drain() {
    if (!planner_.empty()) cycle_start();
    while (!planner_.empty()) execute_oldest(Reason::Drain);
  }

  void sync() {
    drain();
    running_ = false;
    main_clock_ = std::max(main_clock_, stepper_clock_);
  }

  void finish() {
    est_.total_s = stepper_clock_;
    double pen_z = std::numeric_limits<double>::infinity();
    for (const MotionLine& m : motion_lines_) {
      if (line_time_[std::size_t(m.line_no - 1)] > 0) pen_z = std::min(pen_z, m.z_to);
    }
    for (const MotionLine& m : motion_lines_) {
      const double t = line_time_[std::size_t(m.line_no - 1)];
      est_.line_no.push_back(m.line_no);
      est_.line_s.push_back(t);
      const std::size_t k = std::size_t(m.line_no - 1);
      est_.line_peak_mm_s.push_back(line_joint_[k] > 0 ? line_peak_[k] * line_tool_[k] / line_joint_[k] : 0.0);
      est_.line_peak_feed.push_back(60.0 * line_peak_[k]);
      ++est_.moves;
      if (t > 0 && std::max(m.z_from, m.z_to) <= pen_z + FirmwareSetup::kOnPaperMm) est_.pen_down_s += t;
    }
  }

  FirmwareModel model_;
  FirmwareSetup setup_;
  Workcell cell_;
  FirmwareInterpreter interpreter_;
  GrblPlanner planner_;
  int in_window_ = 0;
  double stepper_clock_ = 0.0, main_clock_ = 0.0;
  bool running_ = false;
  Reason reason_ = Reason::Drain;
  std::vector<double> line_time_, line_peak_, line_tool_, line_joint_;
  std::vector<MotionLine> motion_lines_;
  FirmwareEstimate est_;
};

}  // namespace

std::optional<double> seconds_on_board(const std::string& gcode, const RobotProfile& profile) {
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4) return std::nullopt;
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  return estimate_firmware_time(gcode, profile, board).total_s;
}

FirmwareEstimate estimate_firmware_time(const std::string& gcode, const RobotProfile& profile,
                                        const FirmwareModel& model) {
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    throw std::invalid_argument("the firmware time model covers uarm_swift_pro_4 only, not " +
                                gcode_dialect_name(profile.gcode.dialect));
  FirmwareRun run(profile, model);
  run.run(gcode);
  return run.result();
}

}  // namespace aisketch
