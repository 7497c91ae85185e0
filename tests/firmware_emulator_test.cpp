// The emulator behaves as firmware 4.10 does with what a host sends: E21 for what it refuses, "ok"
// only once the arm is idle, a 20-line queue answering E23, a 128-byte receive buffer that loses what
// arrives while the board is blocked, the 50-character line limit, and motion times that are the
// firmware model's. Talks to it over its pseudo-terminal, byte for byte.
#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <regex>
#include <thread>

#include "robot/firmware/firmware_emulator.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "robot/driver/serial_port.hpp"
#include "robot/driver/uarm_driver.hpp"
#include "kinematics/trajectory_limits.hpp"
#include "kinematics/workcell.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

using Clock = std::chrono::steady_clock;

std::string numbered(int id, const std::string& body) {
  std::string line(1, '#');
  line += std::to_string(id);
  line += ' ';
  line += body;
  line += '\n';
  return line;
}

class EmulatorTest : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());

  static void ready(SerialPort& port) {
    for (int i = 0; i < 50; ++i) {
      const auto line = port.read_line(0.1);
      if (line && line->rfind("@1", 0) == 0) return;
    }
    FAIL() << "no ready line";
  }
  // Replies ("$id code") until `count` have come or timeout_s passes.
  static std::map<int, std::string> replies(SerialPort& port, std::size_t count, double timeout_s) {
    std::map<int, std::string> out;
    static const std::regex re(R"(^\$(\d+) (ok|E\d+).*$)");
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (out.size() < count && Clock::now() < deadline) {
      const auto line = port.read_line(0.05);
      std::smatch m;
      if (line && std::regex_match(*line, m, re)) out[std::stoi(m[1])] = m[2];
    }
    return out;
  }
};

TEST_F(EmulatorTest, Firmware410RefusesM204WithoutAAndOverlongLines) {
  FirmwareEmulator emu(profile);
  SerialPort port(emu.device());
  ready(port);
  port.write_line("#1 M204 P800 R800 T800");
  port.write_line("#2 M204 A20");
  port.write_line("#3 G1 X200.0000000 Y0.0000000000 Z60.000000000 F50.000000");
  port.write_line("#4 M2400 S3");
  const auto r = replies(port, 4, 5.0);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r.at(1), "E21");
  EXPECT_EQ(r.at(2), "ok");
  EXPECT_EQ(r.at(3), "E21") << "52 characters without spaces: over the 50-character limit";
  EXPECT_EQ(r.at(4), "ok");
}

TEST_F(EmulatorTest, MotionsAreAnsweredOnlyOnceTheArmIsIdle) {
  EmulatorOptions o;
  o.time_scale = 0.05;
  FirmwareEmulator emu(profile, o);
  SerialPort port(emu.device());
  ready(port);
  const std::string gcode = "#1 G1 X200 Y60 Z60 F20\n#2 G1 X200 Y-60 Z60 F20\n";
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  const double model_s = estimate_firmware_time(gcode, profile, board).total_s;
  const auto t0 = Clock::now();
  port.write_line("#1 G1 X200 Y60 Z60 F20");
  port.write_line("#2 G1 X200 Y-60 Z60 F20");
  port.write_line("#3 P2220");  // a query is answered at once, while the arm moves
  std::vector<std::pair<int, double>> order;
  static const std::regex re(R"(^\$(\d+) (ok|E\d+).*$)");
  while (order.size() < 3 && Clock::now() - t0 < std::chrono::seconds(20)) {
    const auto line = port.read_line(0.05);
    std::smatch m;
    if (line && std::regex_match(*line, m, re))
      order.emplace_back(std::stoi(m[1]), std::chrono::duration<double>(Clock::now() - t0).count());
  }
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0].first, 3) << "P2220 first";
  EXPECT_LT(order[0].second, 0.2 * model_s * o.time_scale + 0.05);
  // Both motions are answered together, after both have run.
  EXPECT_EQ(order[1].first, 1);
  EXPECT_EQ(order[2].first, 2);
  EXPECT_GE(order[1].second, 0.9 * model_s * o.time_scale);
  EXPECT_LT(order[2].second - order[1].second, 0.05);
  EXPECT_EQ(emu.executed().size(), 2u);
}

TEST_F(EmulatorTest, TheQueueHoldsTwentyLinesAndAnswersE23Beyond) {
  // With the board's CPU at full time, short commands arrive faster than it executes them.
  FirmwareEmulator emu(profile);
  SerialPort port(emu.device());
  ready(port);
  int id = 1;
  for (int burst = 0; burst < 3; ++burst) {
    std::string text;
    for (int k = 0; k < 12; ++k) text += numbered(id++, "M17");
    port.write_line(text.substr(0, text.size() - 1));
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto r = replies(port, std::size_t(id - 1), 5.0);
  ASSERT_EQ(r.size(), std::size_t(id - 1)) << "every line that reached the board is answered";
  int busy = 0, ok = 0;
  for (const auto& [k, code] : r) {
    if (code == "E23")
      ++busy;
    else if (code == "ok")
      ++ok;
  }
  EXPECT_GT(busy, 0);
  EXPECT_GE(ok, 20);
  EXPECT_EQ(emu.stats().busy_replies, busy);
}

TEST_F(EmulatorTest, BytesArrivingWhileTheBoardIsBlockedBeyond128AreLost) {
  EmulatorOptions o;
  o.time_scale = 0.2;
  FirmwareEmulator emu(profile, o);
  SerialPort port(emu.device());
  ready(port);
  // 80 mm at F10: 240 pieces, so mc_line waits on a full ring for most of it and reads nothing.
  port.write_line("#1 G1 X200 Y80 Z60 F10");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::string text;
  for (int k = 2; k <= 13; ++k) text += numbered(k, "G1 X200 Y" + std::to_string(40 - k) + " Z60 F50");
  ASSERT_GT(text.size(), 250u);
  port.write_line(text.substr(0, text.size() - 1));
  const auto r = replies(port, 13, 10.0);
  const EmulatorStats s = emu.stats();
  EXPECT_EQ(s.bytes_lost, long(text.size()) - 128) << "exactly what did not fit the receive buffer";
  EXPECT_LT(r.size(), 13u) << "lines cut by the loss are never answered";
  EXPECT_EQ(r.count(1), 1u);
}

TEST_F(EmulatorTest, MotionTimesAreTheFirmwareModels) {
  std::vector<Stroke> strokes(4);
  for (int i = 0; i < 4; ++i) {
    const double u = 30 + 25 * i;
    strokes[std::size_t(i)].points = {{u, 20}, {u + 10, 60}, {u, 100}, {u + 5, 140}};
  }
  Trajectory t = time_plan_optimal(order_greedy(strokes, Workcell(profile).home_on_paper()), profile);
  ASSERT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
  const std::string gcode = trajectory_to_gcode(t, profile);
  EmulatorOptions o;
  o.time_scale = 0.1;  // at 0.02 the host's scheduling jitter (a millisecond is 50 board ms) starves the planner
  FirmwareEmulator emu(profile, o);
  DriverOptions d;
  d.time_scale = o.time_scale;
  UarmDriver driver(emu.device(), profile, d);
  driver.wait_ready();
  const StreamResult r = driver.stream(GcodeProgram::parse(gcode, profile), 0, false);
  ASSERT_TRUE(r.completed) << r.error;
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  const FirmwareEstimate est = estimate_firmware_time(gcode, profile, board);
  const EmulatorStats s = emu.stats();
  EXPECT_NEAR(s.moving_s, est.motion_s, 0.05 * est.motion_s);
  EXPECT_NEAR(double(s.blocks), double(est.blocks), 0.01 * est.blocks);
  EXPECT_EQ(s.bytes_lost, 0) << "the driver never overruns the receive buffer";
  EXPECT_EQ(s.busy_replies, 0) << "nor the queue";
}

}  // namespace
}  // namespace aisketch

namespace aisketch {

// Calibration's side of the board: with the motors released a hand moves the arm, P2220 reads where
// the encoders say it is, M17 locks it there and the board counts its steps from that pose.
TEST_F(EmulatorTest, AReleasedArmGoesWhereTheHandPutsItAndM17CountsFromThere) {
  EmulatorOptions o;
  o.time_scale = 0.01;
  o.hand = {Vec3(250, 40, 1.5), Vec3(160, -50, 0.5)};
  FirmwareEmulator emu(profile, o);
  UarmDriver arm(emu.device(), profile, DriverOptions{});
  arm.wait_ready();
  EXPECT_LT((arm.position() - profile.home_mm).norm(), 0.01) << "motors on: the hand has no say";
  arm.command("M2019");
  EXPECT_LT((arm.position() - Vec3(250, 40, 1.5)).norm(), 0.01);
  EXPECT_LT((arm.position() - Vec3(160, -50, 0.5)).norm(), 0.01);
  EXPECT_LT((arm.position() - Vec3(160, -50, 0.5)).norm(), 0.01) << "the last spot stays";
  EXPECT_THROW(arm.command("G1 X200 Y0 Z60 F50"), std::runtime_error) << "motors off: E27";
  arm.command("M17");
  // A move from where the hand left it, not from where the board last drove it.
  arm.command("G1 X160 Y-50 Z10.5 F20");
  EXPECT_LT((arm.position() - Vec3(160, -50, 10.5)).norm(), 0.05);
  const auto moves = emu.executed();
  ASSERT_FALSE(moves.empty());
  EXPECT_LT((moves.back().from - Vec3(160, -50, 0.5)).norm(), 0.01);
}

// M204 saves to the EEPROM: the value outlives a reconnect, each save is counted, and the board
// starts from what the profile records of it.
TEST_F(EmulatorTest, TheEepromKeepsTheG0AccelerationAndCountsItsSaves) {
  EmulatorOptions o;
  o.time_scale = 0.01;
  RobotProfile p = profile;
  p.firmware_settings.board_g0_accel = 3.0;
  FirmwareEmulator emu(p, o);
  EXPECT_DOUBLE_EQ(emu.stats().g0_accel, 3.0);
  {
    UarmDriver arm(emu.device(), p, DriverOptions{});
    arm.wait_ready();
    arm.command("M204 A4.5");
    arm.command("M204 A2");
  }
  EXPECT_EQ(emu.stats().setting_saves, 2);
  EXPECT_DOUBLE_EQ(emu.stats().g0_accel, 2.0);
  emu.reconnect();
  EXPECT_DOUBLE_EQ(emu.stats().g0_accel, 2.0);
}

}  // namespace aisketch

namespace aisketch {

// A second open of a board this open did not reset (DTR stayed up: the driver clears HUPCL) brings no
// ready line; the driver finds the board ready by a position query instead.
TEST_F(EmulatorTest, ABoardThatWasNotResetIsFoundReadyByAQuery) {
  EmulatorOptions o;
  o.time_scale = 0.01;
  FirmwareEmulator emu(profile, o);
  {
    UarmDriver first(emu.device(), profile, DriverOptions{});
    first.wait_ready();
  }
  DriverOptions d;
  d.ready_probe_after_s = 0.3;
  d.ready_timeout_s = 3.0;
  UarmDriver second(emu.device(), profile, d);
  const auto t0 = Clock::now();
  EXPECT_NO_THROW(second.wait_ready());
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t0).count(), 2.0);
  EXPECT_LT((second.position() - profile.home_mm).norm(), 0.01);
}

}  // namespace aisketch
