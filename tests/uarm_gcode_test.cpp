// G-code for firmware 4.x: numbered lines under the length limit, at most one G1 per waypoint,
// feedrates in the firmware's joint units and never above its ceiling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <regex>
#include <sstream>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/workcell.hpp"
#include "robot/gcode/feedrate.hpp"
#include "robot/gcode/gcode_lines.hpp"
#include "robot/gcode/uarm_gcode.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/trapezoid_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

TEST(Feedrate, ConversionMatchesTheFirmwareCeiling) {
  GcodeSettings g;
  EXPECT_NEAR(joint_speed_for_feedrate(100, g), 133.333, 1e-3);
  EXPECT_DOUBLE_EQ(feedrate_for_joint_speed(1000, g), 100);
  EXPECT_NEAR(feedrate_for_joint_speed(joint_speed_for_feedrate(37.5, g), g), 37.5, 0.011);
}

TEST(UarmGcode, WaypointsBecomeShortNumberedLines) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const Workcell cell(profile);
  std::vector<Stroke> strokes(3);
  strokes[0].points = {{0, 0}, {160, 160}};
  strokes[1].points = {{160, 0}, {0, 160}, {80, 80}};
  strokes[2].points = {{-0.004, 159.996}};
  Trajectory traj = time_plan_trapezoidal(order_greedy(strokes, cell.home_on_paper()), profile);
  ASSERT_TRUE(solve_joint_angles(traj, UarmKinematics(profile)).empty());
  const std::string gcode = trajectory_to_uarm_gcode(traj, profile);
  std::istringstream in(gcode);
  std::string line;
  int expected_id = 1, moves = 0;
  const std::regex g1(R"(#(\d+) G[01] X(-?[\d.]+) Y(-?[\d.]+) Z(-?[\d.]+) F([\d.]+))");
  while (std::getline(in, line)) {
    if (line.rfind(";", 0) == 0) continue;
    const auto chars = std::count_if(line.begin(), line.end(), [](char c) { return c != ' '; });
    EXPECT_LT(chars, 50) << line;
    ASSERT_EQ(line.rfind(std::string("#").append(std::to_string(expected_id)).append(" "), 0), 0u) << line;
    ++expected_id;
    std::smatch m;
    if (std::regex_match(line, m, g1)) {
      ++moves;
      EXPECT_LE(std::stod(m[5]), 100.0);
      EXPECT_GT(std::stod(m[5]), 0.0);
    } else if (line.find(" M204 ") == std::string::npos) {
      EXPECT_EQ(line, "#1 M2400 S3");
    }
  }
  const auto waypoints =
      std::count_if(traj.samples.begin(), traj.samples.end(), [](const auto& s) { return s.waypoint; });
  EXPECT_LE(moves, waypoints) << "straight runs merged, never split";
  EXPECT_GE(moves, 6) << "the corners of the strokes and the pen changes stay";
}

// compact_number writes what printf's %.*f writes, trailing zeros (and a bare point) dropped and
// "-0" written "0": on many random values, halves and ties at every precision the writers use.
TEST(CompactNumber, IsPrintfsFixedNotationTrimmed) {
  auto printf_way = [](double v, int digits) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
      while (s.back() == '0') s.pop_back();
      if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? std::string("0") : s;
  };
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-400.0, 400.0);
  for (int i = 0; i < 20000; ++i) {
    const int digits = int(rng() % 5);
    const double v = i % 3 == 0 ? std::round(u(rng) * 1000.0) / 1000.0 + 0.0005 : u(rng);
    ASSERT_EQ(compact_number(v, digits), printf_way(v, digits)) << v << " " << digits;
  }
  for (const double v : {0.0, -0.0, -0.004, 0.125, 0.375, 2.5, -2.5, 1e-12, 123456789.125, 1e80, -1e80})
    for (int digits = 0; digits <= 4; ++digits) EXPECT_EQ(compact_number(v, digits), printf_way(v, digits)) << v;
  EXPECT_EQ(compact_number(-0.001, 2), "0");
  EXPECT_EQ(compact_number(12.50, 2), "12.5");
  EXPECT_EQ(compact_number(3.0, 2), "3");
}

}  // namespace
}  // namespace aisketch
