#include "robot/firmware/firmware_time_bound.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "kinematics/workcell.hpp"
#include "kinematics/firmware_constants.hpp"
#include "robot/firmware/firmware_interpreter.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "robot/firmware/firmware_setup.hpp"
#include "robot/firmware/grbl_planner.hpp"
#include "solvers/order_bound.hpp"
#include "solvers/point_table.hpp"
#include "solvers/tour.hpp"

namespace aisketch {

namespace {

using firmware::kG1BaseAccelCap;
using firmware::kStepsPerUnit;

constexpr double kEndMatchMm = 0.02;  // a plan's stroke end is a file run's end this close (written at 0.01 mm)

// One planner block of a drawing line, relaxed to what its kind allows at best.
struct DrawBlock {
  Vec3 unit{0, 0, 0};
  double length = 0;       // units
  double accel = 0;        // units/min²
  double nominal_sqr = 0;  // (units/min)²: the F ceiling, or the drawing cap's joint speed on the line if lower
  double tool_mm = 0;
};

// Grbl's junction speed² limit between blocks of unit directions `in` then `out` at acceleration a.
double junction_sqr(const Vec3& in, const Vec3& out, double a, double deviation) {
  return grbl_junction_sqr(-in.dot(out), a, deviation);
}

// Each block's least time within a stroke of blocks entered and left at no more than the given speeds²
// ((units/min)², the junction limits with the drop before and the lift after): the reverse and the
// forward pass give every block its highest entry speed (junctions at the larger of their two blocks'
// accelerations, so either direction is covered; no block above the joint speed at which its line
// carries the tool at the drawing cap, the line's joint travel per tool millimetre taken over the
// whole line as the estimator reads the tool's speed), then each block's ramp. Seconds.
double stroke_seconds(const std::vector<DrawBlock>& b, double deviation, double entry_sqr, double exit_sqr) {
  const std::size_t n = b.size();
  if (n == 0) return 0.0;
  std::vector<double> entry(n + 1);  // entry[n]: the exit of the last block
  entry[0] = std::min(b.front().nominal_sqr, entry_sqr);
  entry[n] = std::min(b.back().nominal_sqr, exit_sqr);
  for (std::size_t k = 1; k < n; ++k)
    entry[k] = std::min({b[k - 1].nominal_sqr, b[k].nominal_sqr,
                         junction_sqr(b[k - 1].unit, b[k].unit, std::max(b[k - 1].accel, b[k].accel), deviation)});
  for (std::size_t k = n; k-- > 0;) entry[k] = std::min(entry[k], entry[k + 1] + 2 * b[k].accel * b[k].length);
  for (std::size_t k = 0; k < n; ++k) entry[k + 1] = std::min(entry[k + 1], entry[k] + 2 * b[k].accel * b[k].length);
  double s = 0, top = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double ramp =
        60.0 * grbl_block_minutes(b[k].length, entry[k], std::sqrt(entry[k + 1]), b[k].nominal_sqr, b[k].accel, top);
    s += ramp;
  }
  return s;
}

// Where a drawn run leaves the paper or meets it: the paper point, and the direction of the run's block
// there pointing out of the run (the last block's, or the first block's reversed), with its relaxed
// acceleration and its top speed.
struct RunEnd {
  Vec2 paper{0, 0};
  Vec3 outward{0, 0, 0};
  double accel = 0;        // units/min²
  double nominal_sqr = 0;  // (units/min)²
};

struct FileDrawing {
  double pen_down_mm = 0;
  std::vector<std::vector<DrawBlock>> runs_blocks;  // run k ends at ends[2k] (its start) and ends[2k + 1]
  double deviation = 0;                             // units, the file's $11 (the board's before any)
  double g0_accel = 0;  // units/s², the last M204 A before the first move (the pen-up moves run at it)
  std::vector<RunEnd> ends;
};

FileDrawing read_drawing(const std::string& gcode, const RobotProfile& profile, const FirmwareSetup& fw) {
  FileDrawing out;
  out.deviation = fw.junction_deviation;
  const Workcell cell(profile);
  const double max_sqr = fw.max_feed * fw.max_feed, g1_arm_accel = firmware::g1_accel(fw.max_feed);
  FirmwareInterpreter interp(profile, profile.home_mm, fw.board_g0_accel);
  std::array<std::int32_t, 3> pos{0, 0, 0};
  std::vector<DrawBlock> run;
  Vec2 run_start{0, 0};
  auto close_run = [&](const Vec2& last_paper) {
    if (run.empty()) return;
    for (const DrawBlock& b : run) out.pen_down_mm += b.tool_mm;
    out.ends.push_back({run_start, -run.front().unit, run.front().accel, run.front().nominal_sqr});
    out.ends.push_back({last_paper, run.back().unit, run.back().accel, run.back().nominal_sqr});
    out.runs_blocks.push_back(std::move(run));
    run.clear();
  };
  std::istringstream in(gcode);
  std::string line;
  int no = 0;
  bool moved = false;
  out.g0_accel = interp.g0_accel();
  Vec2 last_paper{0, 0};
  while (std::getline(in, line)) {
    ++no;
    const Vec3 from = interp.commanded_mm();
    const FirmwareLine fl = interp.interpret(line, no);
    if (!moved) out.g0_accel = interp.g0_accel();
    if (fl.pieces.empty()) continue;
    moved = true;
    out.deviation = interp.junction_deviation();
    const bool drawing = std::abs(cell.height_above_paper(from)) <= FirmwareSetup::kOnPaperMm &&
                         std::abs(cell.height_above_paper(fl.target)) <= FirmwareSetup::kOnPaperMm;
    if (!drawing) close_run(last_paper);
    // The line's joint travel per tool millimetre over all its blocks (one block's is noisy: its steps
    // are truncated), as the estimator reads the tool's speed from the joints'.
    const std::size_t first = run.size();
    double line_units = 0, line_tool = 0;
    for (const FirmwarePiece& piece : fl.pieces) {
      Vec3 d(0, 0, 0);
      for (int i = 0; i < 3; ++i) d[i] = (piece.steps[std::size_t(i)] - pos[std::size_t(i)]) / kStepsPerUnit;
      pos = piece.steps;
      const double length = d.norm();
      if (!drawing || length == 0) continue;
      const Vec3 u = d / length;
      // The block's acceleration at the best its line's kind allows: the axis moving most sets it.
      std::array<double, 3> cap{};
      if (fl.mode == 0)
        cap = piece.accel;
      else
        cap = {g1_arm_accel * 3600.0, g1_arm_accel * 3600.0, kG1BaseAccelCap * 3600.0};
      double a = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i)
        if (u[i] != 0) a = std::min(a, cap[std::size_t(i)] / std::abs(u[i]));
      if (run.empty()) run_start = cell.robot_to_paper(from);
      run.push_back({u, length, a, max_sqr, piece.tool_mm});
      line_units += length;
      line_tool += piece.tool_mm;
    }
    if (line_tool > 0) {
      const double v = std::min(fw.max_feed, 60.0 * fw.draw_speed_mm_s * line_units / line_tool);
      for (std::size_t k = first; k < run.size(); ++k) run[k].nominal_sqr = v * v;
    }
    last_paper = cell.robot_to_paper(fl.target);
  }
  close_run(last_paper);
  return out;
}

// The pen-up part's move cost: a lift, hop and drop at the F ceiling between two paper points, entered
// and left at the highest speed the drawing on either side allows, at least the travel cap's time
// over the distance; home moves start and end at rest. The smaller of the two directions.
class MoveBoundCost final : public MoveCost {
 public:
  MoveBoundCost(const RobotProfile& profile, const FirmwareSetup& fw, double g0_accel, double deviation,
                const Vec2& home, const std::vector<RunEnd>& ends)
      : deviation_(deviation),
        max_sqr_(fw.max_feed * fw.max_feed),
        pen_(profile, g0_accel),
        home_(home),
        home_end_(pen_.resting_at(profile.home_mm)),
        ends_(ends),
        travel_mm_s_(fw.travel_speed_mm_s) {}

  double operator()(const Vec2& a, const Vec2& b) const override {
    const Info& ia = info(a);
    const Info& ib = info(b);
    // The hop travels at least the two points' distance on the paper (from home: across it).
    FirmwarePenUpCost::Boundary forward{ia.speed_sqr, ib.speed_sqr, true, travel_mm_s_},
        backward{ib.speed_sqr, ia.speed_sqr, true, travel_mm_s_};
    return std::min(pen_.between(a, ia.end, b, ib.end, forward), pen_.between(b, ib.end, a, ia.end, backward));
  }
  double lower_bound(double d) const override { return d / travel_mm_s_; }
  // The highest speed² the board carries between a run's end block and the lift there (or the drop
  // there and the block reversed, the same angle): Grbl's junction limit at the larger acceleration of
  // the two, and no faster than the block's own top speed.
  double speed_sqr(const RunEnd& e, const FirmwarePenUpCost::End& lift) const {
    const double j =
        lift.length > 0 ? junction_sqr(e.outward, lift.up, std::max(e.accel, lift.accel), deviation_) : max_sqr_;
    return std::min(e.nominal_sqr, j);
  }
  double speed_sqr(const RunEnd& e) const { return speed_sqr(e, pen_.end(e.paper)); }
  int matched() const {
    int k = 0;
    for (const Info& i : cache_) k += i.matched ? 1 : 0;
    return k;
  }

 private:
  struct Info {
    FirmwarePenUpCost::End end;
    double speed_sqr = 0;
    bool matched = false;
  };

  const Info& info(const Vec2& p) const {
    const auto [index, added] = index_.insert(p);
    if (!added) return cache_[index];
    Info i;
    if (p == home_) {
      i.end = home_end_;
    } else {
      i.end = pen_.end(p);
      i.speed_sqr = max_sqr_;  // a point the file does not draw from or to: anything
      // Every run of the file that ends here (coincident ends of two runs: the faster).
      double best = -1;
      for (const RunEnd& e : ends_) {
        if ((e.paper - p).norm() > kEndMatchMm) continue;
        best = std::max(best, speed_sqr(e, i.end));
      }
      if (best >= 0) {
        i.matched = true;
        i.speed_sqr = best;
      }
    }
    cache_.push_back(i);  // a deque: references given out stay valid
    return cache_.back();
  }

  double deviation_, max_sqr_;
  FirmwarePenUpCost pen_;
  Vec2 home_;
  FirmwarePenUpCost::End home_end_;
  const std::vector<RunEnd>& ends_;
  double travel_mm_s_;
  mutable PointTable index_;
  mutable std::deque<Info> cache_;  // by index_'s numbering
};

}  // namespace

FirmwareTimeBound firmware_time_bound(const Plan& plan, const std::string& gcode, const RobotProfile& profile,
                                      const TimeBoundOptions& options) {
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    throw std::invalid_argument("the firmware time bound covers uarm_swift_pro_4 only, not " +
                                gcode_dialect_name(profile.gcode.dialect));
  const FirmwareSetup fw = firmware_setup(profile);
  const FileDrawing drawing = read_drawing(gcode, profile, fw);
  FirmwareTimeBound b;
  b.pen_down_mm = drawing.pen_down_mm;
  b.drawn_runs = int(drawing.runs_blocks.size());
  // A pen-up G1 hop runs at up to the G1's acceleration at the ceiling: the pen-up blocks get the larger.
  const MoveBoundCost cost(profile, fw, std::max(drawing.g0_accel, firmware::g1_accel(fw.max_feed)), drawing.deviation,
                           plan.home_mm, drawing.ends);
  for (std::size_t k = 0; k < drawing.runs_blocks.size(); ++k) {
    b.pen_down_s += stroke_seconds(drawing.runs_blocks[k], drawing.deviation, cost.speed_sqr(drawing.ends[2 * k]),
                                   cost.speed_sqr(drawing.ends[2 * k + 1]));
  }
  BoundOptions bo;
  bo.time_limit_ms = options.time_limit_ms;
  if (!plan.steps.empty()) bo.upper_bound = b.pen_up_order_s = Tour(plan.strokes, plan.home_mm, plan.steps).total(cost);
  const OrderBound order = order_lower_bound(plan.strokes, plan.home_mm, cost, bo);
  b.pen_up_s = order.value;
  b.pen_up_method = order.method;
  b.ends_matched = cost.matched();
  return b;
}

}  // namespace aisketch
