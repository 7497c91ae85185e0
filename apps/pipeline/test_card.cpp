#include "apps/pipeline/test_card.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "apps/pipeline/plan_pipeline.hpp"
#include "kinematics/workcell.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace aisketch {

namespace {

Stroke circle(const Vec2& centre, double radius_mm) {
  Stroke s;
  s.closed = true;
  const int n = std::max(24, int(std::ceil(2 * M_PI * radius_mm / 1.0)));
  for (int k = 0; k < n; ++k)
    s.points.emplace_back(centre + radius_mm * Vec2(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n)));
  return s;
}

}  // namespace

std::vector<TestCardRow> test_card_rows(int count) {
  if (count < 2 || count > 8) throw std::invalid_argument("a test card has 2 to 8 rows, not " + std::to_string(count));
  std::vector<TestCardRow> rows;
  for (int k = 0; k < count; ++k) {
    const double f = double(k) / (count - 1);
    // Speeds spaced evenly in ratio, accelerations evenly: both end at what the vendor documents.
    const double speed = 20.0 * std::pow(100.0 / 20.0, f);
    const double accel = 1.3 + (FirmwareSettings::kDocumentedMaxG0Accel - 1.3) * f;
    rows.push_back({std::round(speed), std::round(accel * 10.0) / 10.0});
  }
  return rows;
}

std::vector<Stroke> test_card_row_strokes(const RobotProfile& profile, int row, int rows) {
  const Workcell cell(profile);
  const double w = cell.paper_width_mm(), h = cell.paper_height_mm();
  const double band = h / rows, v = band * (row + 0.5);
  const double r_big = std::min(0.3 * band, 0.08 * w), r_small = 0.4 * r_big;
  std::vector<Stroke> strokes;
  Stroke line;
  line.points = {{0.06 * w, v}, {0.55 * w, v}};
  strokes.push_back(line);
  strokes.push_back(circle({0.55 * w + 0.1 * w + r_big, v}, r_big));
  strokes.push_back(circle({0.94 * w - r_small, v}, r_small));
  return strokes;
}

RobotProfile test_card_row_profile(const RobotProfile& profile, const TestCardRow& row, double board_g0_accel) {
  RobotProfile p = profile;
  p.motion.draw_speed_mm_s = {row.draw_speed_mm_s, "test card row"};
  p.firmware_settings.g0_accel = {row.g0_accel, LimitSource::Document, "test card row"};
  p.firmware_settings.board_g0_accel = board_g0_accel;
  return p;
}

std::string test_card_gcode(const RobotProfile& profile, const std::vector<TestCardRow>& rows, double* board_after) {
  if (profile.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    throw std::invalid_argument("the test card is drawn by firmware 4.x arms only");
  std::string gcode;
  double board = profile.firmware_settings.board_g0_accel_or_fresh();
  for (std::size_t k = 0; k < rows.size(); ++k) {
    PlanOptions o;
    o.input = "test card row " + std::to_string(k + 1);
    o.profile = test_card_row_profile(profile, rows[k], board);
    SketchStrokes s;
    s.format = SketchFormat::Svg;
    s.strokes = test_card_row_strokes(profile, int(k), int(rows.size()));
    const PlanOutcome plan = order_and_time_strokes(std::move(s), o);
    if (!plan.limit_issues.empty())
      throw std::invalid_argument("test card row " + std::to_string(k + 1) + " leaves the arm's limits");
    gcode += "; test card row " + std::to_string(k + 1) + ": " + std::to_string(int(rows[k].draw_speed_mm_s)) +
             " mm/s, A" + std::to_string(rows[k].g0_accel).substr(0, 3) + "\n";
    const std::string row_gcode = trajectory_to_gcode(plan.trajectory, o.profile);
    if (row_gcode.find("M204 A") != std::string::npos) board = rows[k].g0_accel;  // the row saved its acceleration
    gcode += row_gcode;
  }
  if (board_after) *board_after = board;
  return gcode;
}

}  // namespace aisketch
