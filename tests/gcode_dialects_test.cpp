// The three G-code dialects round-trip through the parser, and the firmware 4.x time model matches
// hand-computed cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_parser.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "robot/gcode/pen_up_heights.hpp"
#include "robot/firmware/rapid_moves.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "solvers/trapezoid_timing.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

Trajectory random_drawing(const RobotProfile& profile, uint32_t seed) {
  const Workcell cell(profile);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm());
  std::vector<Stroke> strokes(12);
  for (auto& s : strokes) {
    const int n = 1 + int(rng() % 5);
    for (int i = 0; i < n; ++i) s.points.emplace_back(u(rng), v(rng));
  }
  Trajectory t = time_plan_trapezoidal(order_greedy(strokes, cell.home_on_paper()), profile);
  EXPECT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
  return t;
}

// Strokes as portraits are drawn: random walks of short steps that turn a little each time.
struct WalkShape {
  double margin_mm;  // start points at least this far inside the paper
  int strokes, points;
  double step_min_mm, step_max_mm, max_turn_rad, first_heading_scale;
};

std::vector<Stroke> random_walks(std::mt19937& rng, const Workcell& cell, const WalkShape& w) {
  std::uniform_real_distribution<double> u(w.margin_mm, cell.paper_width_mm() - w.margin_mm),
      v(w.margin_mm, cell.paper_height_mm() - w.margin_mm), step(w.step_min_mm, w.step_max_mm),
      turn(-w.max_turn_rad, w.max_turn_rad);
  std::vector<Stroke> strokes(std::size_t(w.strokes));
  for (Stroke& st : strokes) {
    Vec2 p(u(rng), v(rng));
    double heading = turn(rng) * w.first_heading_scale;
    for (int i = 0; i < w.points; ++i, heading += turn(rng)) {
      st.points.push_back(p);
      p += step(rng) * Vec2(std::cos(heading), std::sin(heading));
    }
  }
  return strokes;
}

class Dialects : public ::testing::TestWithParam<std::string> {};

TEST_P(Dialects, WhatIsWrittenParsesBackToTheWaypoints) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  profile.gcode.dialect = parse_gcode_dialect(GetParam());
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const Trajectory t = random_drawing(profile, seed);
    const std::string gcode = trajectory_to_gcode(t, profile);
    const std::vector<ToolpathPoint> path = gcode_toolpath(gcode, profile);
    const Workcell cell(profile);
    if (GetParam() == "grbl") {
      // A plotter draws the same pen-down segments, in the same order.
      std::vector<std::pair<Vec2, Vec2>> planned, parsed;
      Vec2 last(0, 0);
      for (const auto& s : t.samples) {
        if (!s.waypoint) continue;
        const Vec2 uv = cell.robot_to_paper(s.tool_mm);
        if (s.phase == MotionPhase::Draw) planned.emplace_back(last, uv);
        last = uv;
      }
      for (std::size_t i = 1; i < path.size(); ++i) {
        if (path[i].pen_down && path[i - 1].pen_down && !path[i].rapid) {
          parsed.emplace_back(cell.robot_to_paper(path[i - 1].tool_mm), cell.robot_to_paper(path[i].tool_mm));
        }
      }
      ASSERT_EQ(parsed.size(), planned.size()) << seed;
      for (std::size_t i = 0; i < parsed.size(); ++i) {
        EXPECT_LT((parsed[i].first - planned[i].first).norm(), 2e-3);
        EXPECT_LT((parsed[i].second - planned[i].second).norm(), 2e-3);
      }
      EXPECT_FALSE(path.back().pen_down);
    } else {
      std::vector<const TrajectorySample*> waypoints;
      for (const auto& s : t.samples)
        if (s.waypoint) waypoints.push_back(&s);
      ASSERT_LE(path.size(), waypoints.size());
      // Firmware 4.x merges straight runs: its points are waypoints, in order, and every waypoint left
      // out lies within the merge tolerance of the line that replaced it. Its pen-up hops may cross
      // at another height, from clearance up to the highest tried (robot/gcode/pen_up_heights.hpp).
      const double clear = profile.paper.z_mm + profile.pen_clearance_mm;
      const double highest = clear + kPenUpHeightSteps[std::size(kPenUpHeightSteps) - 1];
      auto written_as = [&](const Vec3& written, const Vec3& planned) {
        if ((written - planned).norm() < 0.01) return true;
        const bool same_spot = (written - planned).head<2>().norm() < 0.01;
        return same_spot && planned.z() >= clear - 0.01 && written.z() >= clear - 0.01 && written.z() <= highest + 0.01;
      };
      std::size_t w = 0;
      for (std::size_t i = 0; i < path.size(); ++i) {
        const std::size_t from = w;
        while (w < waypoints.size() && !written_as(path[i].tool_mm, waypoints[w]->tool_mm)) ++w;
        ASSERT_LT(w, waypoints.size()) << "point " << i << " is no waypoint";
        if (i > 0 && path[i].pen_down && path[i - 1].pen_down) {
          const Vec3 a = path[i - 1].tool_mm, b = path[i].tool_mm;
          for (std::size_t k = from; k < w; ++k) {
            const Vec3 p = waypoints[k]->tool_mm;
            const double u = std::clamp((p - a).dot(b - a) / std::max(1e-12, (b - a).squaredNorm()), 0.0, 1.0);
            EXPECT_LT((p - (a + u * (b - a))).norm(), 0.05 + 0.01) << "waypoint " << k;
          }
        }
        EXPECT_EQ(path[i].pen_down, waypoints[w]->tool_mm.z() <= profile.paper.z_mm + 1e-3);
        EXPECT_GT(path[i].feed, 0.0);
        EXPECT_LE(path[i].feed, profile.gcode.max_feedrate);
        ++w;
      }
      for (const GcodeCommand& c : parse_gcode(gcode)) EXPECT_GT(c.id, 0) << "uArm lines are numbered";
    }
  }
}

// M204 and $N= save to the board's EEPROM: no writer saves more than one setting per drawing, none
// after the first move, and none outside the documented 0–5; the firmware model counts the same.
TEST_P(Dialects, NoWriterSavesMoreThanOneSettingOrAnyAfterTheFirstMove) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  profile.gcode.dialect = parse_gcode_dialect(GetParam());
  for (uint32_t seed = 1; seed <= 8; ++seed) {
    const std::string gcode = trajectory_to_gcode(random_drawing(profile, seed), profile);
    int saves = 0;
    bool moved = false;
    for (const GcodeCommand& c : parse_gcode(gcode)) {
      if (c.code == "G0" || c.code == "G1") moved = true;
      if (c.code == "M204") {
        ++saves;
        EXPECT_FALSE(moved) << "line " << c.line_no;
        EXPECT_GE(c.words.at('A'), 0.0);
        EXPECT_LE(c.words.at('A'), FirmwareSettings::kDocumentedMaxG0Accel);
      }
    }
    std::istringstream lines(gcode);
    for (std::string line; std::getline(lines, line);) {
      const std::string body = line.substr(0, line.find(';'));
      EXPECT_EQ(body.find('$'), std::string::npos) << "a $N= setting line: " << line;
    }
    EXPECT_LE(saves, 1) << "seed " << seed;
    if (GetParam() != "uarm_swift_pro_4") {
      EXPECT_EQ(saves, 0);
      continue;
    }
    const BoardWear wear = estimate_firmware_time(gcode, profile).board_wear;
    EXPECT_EQ(wear.setting_saves, saves);
    EXPECT_EQ(wear.saves_after_first_move, 0);
    EXPECT_EQ(wear.m204_outside_documented, 0);
    EXPECT_LE(wear.eeprom_byte_writes, 12) << "one M204: three floats";
  }
}

INSTANTIATE_TEST_SUITE_P(All, Dialects, ::testing::Values("uarm_swift_pro_4", "uarm_swift_pro_3", "grbl"));

TEST(Gcode, FirmwareFourSetsPenModeAndOnlyCommandsFirmware410Accepts) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const std::string gcode = trajectory_to_gcode(random_drawing(profile, seed), profile);
    const auto cmds = parse_gcode(gcode);
    ASSERT_GE(cmds.size(), 3u);
    EXPECT_EQ(cmds[0].code, "M2400");
    const std::size_t first_move = cmds[1].code == "M204" ? 2 : 1;
    EXPECT_EQ(cmds[first_move].code, "G1") << "the first move starts from wherever the arm is, so it is never a G0";
    // One M204, only as A, within the documented 0–5, before the first move and only where some G0
    // follows; no setting saved after it. Each pen-down G0 drives no joint harder than a G1 may (the
    // joints' share of the move, computed here from the kinematics).
    const FirmwareSettings& fw = profile.firmware_settings;
    const UarmKinematics arm(profile);
    int m204 = 0, g0 = 0;
    bool moved = false;
    Vec3 at = profile.home_mm;
    for (std::size_t i = 1; i < cmds.size(); ++i) {
      const GcodeCommand& c = cmds[i];
      if (c.code == "M204") {
        ++m204;
        EXPECT_FALSE(moved) << "a setting saved after the first move, line " << c.line_no;
        EXPECT_EQ(c.words.size(), 1u) << "line " << c.line_no;
        ASSERT_TRUE(c.has('A')) << "line " << c.line_no;
        EXPECT_EQ(c.words.at('A'), fw.g0_accel.value) << "line " << c.line_no;
        EXPECT_LE(c.words.at('A'), FirmwareSettings::kDocumentedMaxG0Accel);
        continue;
      }
      ASSERT_TRUE(c.code == "G1" || c.code == "G0") << "line " << c.line_no;
      moved = true;
      const Vec3 to(c.words.at('X'), c.words.at('Y'), c.words.at('Z'));
      if (c.code == "G0") {
        ++g0;
        const bool drawing = at.z() <= profile.paper.z_mm + 1e-3 && to.z() <= profile.paper.z_mm + 1e-3;
        const auto qa = arm.inverse(at), qb = arm.inverse(to);
        ASSERT_TRUE(qa && qb) << "line " << c.line_no;
        const Vec3 d(std::abs(qb->lower - qa->lower), std::abs(qb->upper - qa->upper), std::abs(qb->base - qa->base));
        if (drawing && d.maxCoeff() > 0) {
          const Vec3 acc = fw.g0_accel.value * d / d.maxCoeff();
          EXPECT_LE(acc[2], fw.pen_down_base_accel.value + 1e-6) << "base driven too hard pen-down, line " << c.line_no;
          EXPECT_LE(std::max(acc[0], acc[1]), fw.pen_down_arm_accel.value + 1e-6) << "line " << c.line_no;
        }
      }
      at = to;
    }
    EXPECT_EQ(m204, g0 > 0 ? 1 : 0) << "seed " << seed;
    const FirmwareEstimate est = estimate_firmware_time(gcode, profile);
    EXPECT_TRUE(est.errors.empty()) << est.errors.front().code << " on line " << est.errors.front().line_no << ": "
                                    << est.errors.front().why;
    EXPECT_EQ(est.long_lines, 0);
  }
}

TEST(Gcode, FirmwareFourSavesNothingWhereTheBoardHoldsTheAccelerationAlready) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  const Trajectory t = random_drawing(profile, 3);
  const std::string fresh = trajectory_to_gcode(t, profile);
  profile.firmware_settings.board_g0_accel = profile.firmware_settings.g0_accel.value;
  const std::string known = trajectory_to_gcode(t, profile);
  EXPECT_NE(fresh.find("M204 A"), std::string::npos);
  EXPECT_EQ(known.find("M204"), std::string::npos);
  // The model starts from what the profile says the board holds, so both time alike.
  const FirmwareEstimate a = estimate_firmware_time(fresh, profile), b = estimate_firmware_time(known, profile);
  EXPECT_EQ(b.board_wear.setting_saves, 0);
  EXPECT_EQ(a.board_wear.setting_saves, 1);
  EXPECT_NEAR(a.total_s, b.total_s, 1e-3);
}

// The tool at 401 evenly spaced points of the joints' straight line from a to b, as firmware 4.10
// moves a G0 (computed here, independently of robot/rapid_moves); empty if an end is out of reach.
std::vector<Vec3> joint_line(const UarmKinematics& arm, const Vec3& a, const Vec3& b) {
  const auto qa = arm.inverse(a), qb = arm.inverse(b);
  std::vector<Vec3> path;
  if (!qa || !qb) return path;
  for (int k = 0; k <= 400; ++k) {
    const double s = k / 400.0;
    path.push_back(arm.forward({qa->base + s * (qb->base - qa->base), qa->lower + s * (qb->lower - qa->lower),
                                qa->upper + s * (qb->upper - qa->upper)}));
  }
  return path;
}

// Every G0 the 4.x writer emits, followed as firmware 4.10 runs it (the joints' straight line, here
// at 400 points): a pen-up one stays on or above the paper and moves sideways below clearance height
// only where it leaves or meets the paper; a pen-down one stays on its straight line.
TEST(Gcode, FirmwareFourRapidsStayClearOfThePaperAlongTheirJointPath) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const UarmKinematics arm(profile);
  const double paper = profile.paper.z_mm, clear = paper + profile.pen_clearance_mm;
  int rapids = 0, drawing_rapids = 0, lifts_as_g1 = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    // Odd seeds: long random lines; even ones: random walks of 1–4 mm steps, as portraits are drawn.
    std::string gcode;
    if (seed % 2) {
      gcode = trajectory_to_gcode(random_drawing(profile, seed), profile);
    } else {
      const Workcell cell(profile);
      std::mt19937 rng(seed);
      const std::vector<Stroke> strokes = random_walks(rng, cell, {20, 6, 12, 1, 4, 0.8, 4});
      Trajectory t = time_plan_trapezoidal(order_greedy(strokes, cell.home_on_paper()), profile);
      ASSERT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());
      gcode = trajectory_to_gcode(t, profile);
    }
    Vec3 at = profile.home_mm;
    for (const GcodeCommand& c : parse_gcode(gcode)) {
      if (c.code != "G0" && c.code != "G1") continue;
      const Vec3 to(c.words.at('X'), c.words.at('Y'), c.words.at('Z'));
      const bool drawing = at.z() <= paper + 1e-3 && to.z() <= paper + 1e-3;
      if (c.code == "G0" && drawing) {
        // A drawing G0 draws its straight line within the rapid deviation.
        ++drawing_rapids;
        const std::vector<Vec3> path = joint_line(arm, at, to);
        ASSERT_FALSE(path.empty()) << "line " << c.line_no;
        const Vec3 ab = to - at;
        for (std::size_t k = 0; k < path.size(); ++k) {
          const Vec3& p = path[k];
          const double t = std::clamp((p - at).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
          ASSERT_LE((p - (at + t * ab)).norm(), share_path_tolerance(kDefaultPathToleranceMm).bow_mm + 1e-4)
              << "line " << c.line_no << " at point " << k;
        }
        at = to;
        continue;
      }
      const bool vertical = std::hypot(to.x() - at.x(), to.y() - at.y()) < 1e-6;
      if (c.code == "G1" && vertical && std::min(at.z(), to.z()) <= paper + 1e-3 && c.line_no > 4) ++lifts_as_g1;
      if (c.code == "G0") {
        ++rapids;
        const std::vector<Vec3> path = joint_line(arm, at, to);
        ASSERT_FALSE(path.empty()) << "line " << c.line_no;
        for (std::size_t k = 0; k < path.size(); ++k) {
          const Vec3& p = path[k];
          ASSERT_GE(p.z(), paper - 0.02) << "line " << c.line_no << " at point " << k;
          if (p.z() < clear - 0.02) {
            const double off =
                std::min(std::hypot(p.x() - at.x(), p.y() - at.y()), std::hypot(p.x() - to.x(), p.y() - to.y()));
            ASSERT_LE(off, 0.1) << "sideways below clearance, line " << c.line_no << " at point " << k;
          }
        }
      }
      at = to;
    }
  }
  EXPECT_GT(rapids, 100) << "pen-up moves go as G0 where that is safe";
  EXPECT_GT(drawing_rapids, 100) << "and short pen-down lines";
  EXPECT_EQ(lifts_as_g1, 0) << "a lift from or a drop onto the paper is always safe as a G0";
}

// The path firmware 4.10 is sent along (G1 lines straight, drawing G0s along the joints' line) stays
// within the path tolerance of the plan's strokes, and every stroke vertex within it of that path:
// corner blending, merged lines, drawing G0s and rounding together, at several tolerances.
TEST(Gcode, FirmwareFourDrawnPathStaysWithinThePathToleranceOfTheStrokes) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const UarmKinematics arm(profile);
  const Workcell cell(profile);
  const double paper = profile.paper.z_mm;
  auto distance_to = [](const Vec2& p, const std::vector<Vec2>& line) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const Vec2 ab = line[i + 1] - line[i];
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - line[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      best = std::min(best, (p - (line[i] + t * ab)).norm());
    }
    if (line.size() == 1) best = (p - line[0]).norm();
    return best;
  };
  for (const double tolerance : {0.04, kDefaultPathToleranceMm, 0.4}) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
      std::mt19937 rng(seed);
      const std::vector<Stroke> strokes = random_walks(rng, cell, {30, 5, 25, 0.5, 4, 1.2, 3});
      OptimalTimingOptions o;
      o.max_corner_deviation_mm = tolerance;
      Trajectory t = time_plan_optimal(order_greedy(strokes, cell.home_on_paper()), profile, o);
      ASSERT_TRUE(solve_joint_angles(t, arm).empty());
      EXPECT_DOUBLE_EQ(t.path_tolerance_mm, tolerance);
      std::vector<std::vector<Vec2>> robot_strokes;
      for (const Stroke& st : strokes) {
        std::vector<Vec2> r;
        for (const Vec2& q : st.points) r.push_back(cell.paper_to_robot(q).head<2>());
        robot_strokes.push_back(r);
      }
      std::vector<Vec2> drawn;  // every drawn point, 0.02 mm apart at most along G1 lines
      Vec3 at = profile.home_mm;
      int lines = 0;
      for (const GcodeCommand& c : parse_gcode(trajectory_to_gcode(t, profile))) {
        if (c.code != "G0" && c.code != "G1") continue;
        const Vec3 to(c.words.at('X'), c.words.at('Y'), c.words.at('Z'));
        if (at.z() <= paper + 1e-3 && to.z() <= paper + 1e-3) {
          ++lines;
          std::vector<Vec3> path = c.code == "G0" ? joint_line(arm, at, to) : std::vector<Vec3>{};
          if (c.code == "G1") {
            const int n = std::max(1, int(std::ceil((to - at).norm() / 0.02)));
            for (int k = 0; k <= n; ++k) path.push_back(at + (to - at) * (double(k) / n));
          }
          for (const Vec3& p : path) {
            double best = 1e300;
            for (const auto& r : robot_strokes) best = std::min(best, distance_to(p.head<2>(), r));
            ASSERT_LE(best, tolerance + 1e-3) << "tolerance " << tolerance << " seed " << seed << " line " << c.line_no;
            drawn.push_back(p.head<2>());
          }
        }
        at = to;
      }
      EXPECT_GT(lines, 20);
      for (const auto& r : robot_strokes) {
        for (const Vec2& q : r) {
          double best = 1e300;
          for (const Vec2& d : drawn) best = std::min(best, (d - q).norm());
          ASSERT_LE(best, tolerance + 0.02)
              << "a stroke vertex left undrawn; tolerance " << tolerance << " seed " << seed;
        }
      }
    }
  }
}

TEST(Gcode, MalformedWordsNameTheLine) {
  EXPECT_THROW(parse_gcode("G1 X10\nG1 Xabc\n"), std::invalid_argument);
  try {
    parse_gcode("; fine\nG1 X1 Y2\nG1 Y=3\n");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  const auto cmds = parse_gcode("#7 G1 X1.5 Y-2 (comment) Z3 ; trailing\n");
  ASSERT_EQ(cmds.size(), 1u);
  EXPECT_EQ(cmds[0].id, 7);
  EXPECT_DOUBLE_EQ(cmds[0].words.at('Z'), 3.0);
}

TEST(FirmwareEstimator, OneRapidBlockMatchesTheHandComputedTrapezoid) {
  // G0 is one joint-space block at the raw F (units/min, 1 unit = 80°) with the G0 acceleration
  // (10 units/s² on a fresh board) per joint: along the block, a / max|u_i| and F capped at no joint.
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const UarmKinematics arm(profile);
  for (const double f : {20.0, 100.0, 400.0}) {
    for (const Vec3& target : {Vec3(200, 60, 60), Vec3(150, -40, 20), Vec3(201, 0, 60)}) {
      JointAngles q0, q1;
      ASSERT_EQ(arm.solve(profile.home_mm, q0), LimitViolation::None);
      ASSERT_EQ(arm.solve(target, q1), LimitViolation::None);
      const Eigen::Vector3d steps(std::trunc((q1.lower - q0.lower) * 80.0), std::trunc((q1.upper - q0.upper) * 80.0),
                                  std::trunc((q1.base - q0.base) * 80.0));
      const Eigen::Vector3d d = steps / 6400.0;
      const double L = d.norm();
      const double v = f / 60.0, a = 10.0 / (d.cwiseAbs().maxCoeff() / L);
      const double expected = L >= v * v / a ? L / v + v / a : 2.0 * std::sqrt(L / a);
      const std::string gcode = "#1 G0 X" + std::to_string(target.x()) + " Y" + std::to_string(target.y()) + " Z" +
                                std::to_string(target.z()) + " F" + std::to_string(f) + "\n";
      const FirmwareEstimate est = estimate_firmware_time(gcode, profile);
      EXPECT_EQ(est.blocks, 1);
      EXPECT_NEAR(est.total_s, expected, 1e-9) << f << " " << target.transpose();
    }
  }
}

TEST(FirmwareEstimator, ALineIsSplitIntoPiecesAndNeverBeatsTheRestToRestBound) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  // 30 mm at F 10: max(10, 30·30/10) = 90 pieces; 3 mm at F 100: the minimum of 10; F above 100 is 100.
  const FirmwareEstimate slow = estimate_firmware_time("#1 G1 X200 Y30 Z60 F10\n", profile);
  EXPECT_EQ(slow.blocks, 90);
  const FirmwareEstimate fast = estimate_firmware_time("#1 G1 X200 Y3 Z60 F100\n", profile);
  EXPECT_EQ(fast.blocks, 10);
  const FirmwareEstimate capped = estimate_firmware_time("#1 G1 X200 Y3 Z60 F1000\n", profile);
  EXPECT_DOUBLE_EQ(capped.total_s, fast.total_s);
  const FirmwareEstimate two = estimate_firmware_time("#1 G1 X200 Y30 Z60 F10\n#2 G1 X200 Y0 Z60 F10\n", profile);
  EXPECT_EQ(two.line_s.size(), 2u);
  EXPECT_GT(two.total_s, 2 * slow.total_s * 0.95);
  EXPECT_THROW(estimate_firmware_time("#1 G1 X200 Y0 Z60 F10\n",
                                      load_robot_profile(testing::data_dir() + "/robots/uarm_swift_pro_v3.json")),
               std::invalid_argument);
}

TEST(FirmwareEstimator, RefusedLinesAreNamedWithTheBoardsReply) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const FirmwareEstimate est = estimate_firmware_time(
      "#1 M2400 S3\n#2 M204 P800 R800 T800\n#3 G1 X900 Y0 Z0 F10\n#4 G1 X200 Y10 Z60 F50\n#5 M204 A20\n#6 Q7\n",
      profile);
  ASSERT_EQ(est.errors.size(), 3u);
  EXPECT_EQ(est.errors[0].line_no, 2);
  EXPECT_EQ(est.errors[0].code, "E21");
  EXPECT_EQ(est.errors[1].line_no, 3);
  EXPECT_EQ(est.errors[1].code, "E22");
  EXPECT_EQ(est.errors[2].code, "E20");
  EXPECT_EQ(est.moves, 1);
  EXPECT_GT(est.total_s, 0.0);
}

TEST(FirmwareEstimator, CommandNumbersBeyondAnyCodeAreRefusedNotOverflowed) {
  // Found by fuzzing: "M2e10" overflowed the int the code was read into (undefined behaviour).
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const FirmwareEstimate est =
      estimate_firmware_time("#1 M20422000000\n#2 G99999999 X1\n#3 G1 X200 Y10 Z60 F50\n", profile);
  ASSERT_EQ(est.errors.size(), 2u);
  EXPECT_EQ(est.errors[0].code, "E20");
  EXPECT_EQ(est.errors[1].code, "E20");
  EXPECT_EQ(est.moves, 1);
}

TEST(FirmwareEstimator, ShortLinesAreSlowerThanOneLongLineOverTheSamePath) {
  // 17 blocks of look-ahead: a straight 100 mm line cut into 1 mm G1 lines runs far slower than one G1.
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  std::string many = "#1 G1 X150 Y-50 Z0 F100\n", one = many + "#2 G1 X250 Y-50 Z0 F100\n";
  for (int i = 1; i <= 100; ++i)
    many.append("#")
        .append(std::to_string(i + 1))
        .append(" G1 X")
        .append(std::to_string(150 + i))
        .append(" Y-50 Z0 F100\n");
  const FirmwareEstimate a = estimate_firmware_time(many, profile), b = estimate_firmware_time(one, profile);
  EXPECT_GT(a.total_s, 1.5 * b.total_s);
}

TEST(FirmwareFeeds, TheArmNeverOutrunsTheProfilesSpeedsByTheFirmwaresOwnPlanner) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  FirmwareModel board;
  board.cpu = FirmwareCpu::avr();
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const std::string gcode = trajectory_to_gcode(random_drawing(profile, seed), profile);
    const FirmwareEstimate est = estimate_firmware_time(gcode, profile, board);
    const std::vector<ToolpathPoint> path = gcode_toolpath(gcode, profile);
    ASSERT_EQ(est.line_peak_mm_s.size(), path.size());
    int fast = 0;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const bool draw = i > 0 && path[i].pen_down && path[i - 1].pen_down;
      const double cap = draw ? profile.motion.draw_speed_mm_s.value : profile.motion.travel_speed_mm_s.value;
      EXPECT_LE(est.line_peak_mm_s[i], cap * 1.0 + 1e-6) << "seed " << seed << " line " << est.line_no[i];
      fast += est.line_peak_mm_s[i] > 0.5 * cap;
    }
    EXPECT_GT(fast, 0) << "some line runs near its cap";
  }
}

TEST(FirmwareEstimator, TheCpuAndAnAckWindowOnlyEverAddTime) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const std::string gcode = trajectory_to_gcode(random_drawing(profile, seed), profile);
    FirmwareModel ideal;
    FirmwareModel cpu;
    cpu.cpu = FirmwareCpu::avr();
    FirmwareModel window;
    window.window = 8;
    const double t0 = estimate_firmware_time(gcode, profile, ideal).total_s;
    const FirmwareEstimate with_cpu = estimate_firmware_time(gcode, profile, cpu);
    EXPECT_GE(with_cpu.total_s, t0 - 1e-9);
    EXPECT_NEAR(with_cpu.total_s, with_cpu.motion_s + with_cpu.idle_s, 1e-6);
    EXPECT_GE(estimate_firmware_time(gcode, profile, window).total_s, t0 - 1e-9);
  }
}

}  // namespace
}  // namespace aisketch
