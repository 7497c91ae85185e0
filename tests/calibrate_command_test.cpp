// `aisketch calibrate` end to end on the emulator: the released arm is guided (by the emulator's
// scripted hand) onto a tilted paper, the plane is fitted, the test card is drawn and a row picked,
// the user's profile is written (never a shipped one) and then used: drawings planned with it follow
// the plane, save no setting on the board, and stream to the emulator without a refusal.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "kinematics/robot_profile.hpp"
#include "robot/gcode/gcode_parser.hpp"
#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_aisketch;
using testing::run_aisketch_with_input;

// A paper 1 mm above the table at its centre (x 210, y 0), rising 0.02 mm per mm of x and falling
// 0.01 per mm of y.
double tilted_z(double x, double y) { return 1.0 + 0.02 * (x - 210.0) - 0.01 * y; }

std::string hand_at(const std::vector<std::pair<double, double>>& xy) {
  std::string s;
  for (const auto& [x, y] : xy) {
    if (!s.empty()) s += ";";
    s += std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(tilted_z(x, y));
  }
  return s;
}

class CalibrateCommand : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("calibrate");
  void TearDown() override { fs::remove_all(dir); }
};

}  // namespace

TEST_F(CalibrateCommand, FitsTheTiltedPaperDrawsTheCardAndWritesAProfileThatDrawingsFollow) {
  const std::string out = (dir / "my_arm.json").string();
  const std::string hand = hand_at({{275, 65}, {275, -65}, {145, 65}});
  // Enter at each of the three spots, then row 4 of the card.
  const auto r = run_aisketch_with_input(
      {"calibrate", "--port", "emulator", "--emulator-speed", "100", "--emulator-hand", hand, "-o", out, "--json"},
      "\n\n\n4\n");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(r.out);
  const RobotProfile p = load_robot_profile(out);
  EXPECT_NEAR(p.paper.z_mm, 1.0, 0.02);
  EXPECT_NEAR(p.paper.slope_x, 0.02, 2e-4);
  EXPECT_NEAR(p.paper.slope_y, -0.01, 2e-4);
  EXPECT_NEAR(p.pen_clearance_mm, 1.0, 0.02) << "three points: the plane passes through them, clearance is the margin";
  EXPECT_EQ(p.firmware_settings.g0_accel.source, LimitSource::Calibration);
  EXPECT_EQ(summary["calibration"]["card"]["picked"], 4);
  const json rows = summary["calibration"]["card"]["rows"];
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_DOUBLE_EQ(p.motion.draw_speed_mm_s.value, rows[3]["draw_speed_mm_s"].get<double>());
  EXPECT_DOUBLE_EQ(p.firmware_settings.g0_accel.value, rows[3]["g0_accel"].get<double>());
  for (const json& row : rows) EXPECT_LE(row["g0_accel"].get<double>(), FirmwareSettings::kDocumentedMaxG0Accel);
  ASSERT_TRUE(p.firmware_settings.board_g0_accel);
  EXPECT_DOUBLE_EQ(*p.firmware_settings.board_g0_accel, p.firmware_settings.g0_accel.value);
  EXPECT_DOUBLE_EQ(summary["emulator"]["g0_accel"].get<double>(), p.firmware_settings.g0_accel.value)
      << "the board holds what the profile says";
  EXPECT_LE(summary["emulator"]["setting_saves"].get<int>(), 6) << "one per card row at most, and the final one";
  EXPECT_NE(p.name.find("calibrated"), std::string::npos);

  // A drawing planned with the profile follows the plane, and saves nothing on the board.
  const auto plan = run_aisketch({"plan", testing::data_dir() + "/fixtures/demo_portrait.png", "-o",
                                  (dir / "plan").string(), "--robot", out, "-q"});
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const std::string gcode = testing::slurp(dir / "plan" / "drawing.gcode");
  EXPECT_EQ(gcode.find("M204"), std::string::npos);
  int on_paper = 0;
  for (const ToolpathPoint& t : gcode_toolpath(gcode, p)) {
    const double above = t.tool_mm.z() - tilted_z(t.tool_mm.x(), t.tool_mm.y());
    EXPECT_GT(above, -0.05) << "below the paper, line " << t.line_no;
    if (t.pen_down) {
      ++on_paper;
      EXPECT_LT(std::abs(above), 0.05) << "pen down off the paper, line " << t.line_no;
    }
  }
  EXPECT_GT(on_paper, 100);
  const auto sent = run_aisketch({"send", (dir / "plan" / "drawing.gcode").string(), "--port", "emulator",
                                  "--emulator-speed", "200", "--robot", out, "--json", "-q"});
  ASSERT_EQ(sent.exit_code, 0) << sent.err;
  const json s = json::parse(sent.out);
  EXPECT_EQ(s["emulator"]["setting_saves"], 0);
  EXPECT_EQ(s["lost_steps"], false);
}

TEST_F(CalibrateCommand, RefusesToWriteOverAShippedProfile) {
  const std::string shipped = testing::data_dir() + "/robots/my_arm.json";
  const auto r = run_aisketch_with_input(
      {"calibrate", "--port", "emulator", "--emulator-speed", "100", "-o", shipped, "--skip-card"}, "\n\n\n");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("shipped profiles"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(shipped));
}

TEST_F(CalibrateCommand, SpotsOnOneLineOrNoAnswersLeaveNoProfile) {
  const std::string out = (dir / "my_arm.json").string();
  const auto line =
      run_aisketch_with_input({"calibrate", "--port", "emulator", "--emulator-speed", "100", "--emulator-hand",
                               hand_at({{150, -60}, {210, 0}, {270, 60}}), "-o", out, "--skip-card"},
                              "\n\n\n");
  EXPECT_EQ(line.exit_code, 2) << line.err;
  EXPECT_NE(line.err.find("one line"), std::string::npos) << line.err;
  const auto silent = run_aisketch({"calibrate", "--port", "emulator", "--emulator-speed", "100", "-o", out});
  EXPECT_EQ(silent.exit_code, 2) << silent.err;
  EXPECT_NE(silent.err.find("calibration cancelled"), std::string::npos) << silent.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace aisketch
