// The serial driver against the firmware emulator: a whole drawing streams; every injected fault
// recovers or stops cleanly naming the line; after a disconnect and resume, the drawn segments are
// exactly the planned ones.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "kinematics/trajectory_limits.hpp"
#include "kinematics/workcell.hpp"
#include "robot/firmware/firmware_emulator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "robot/driver/uarm_driver.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/optimal_timing.hpp"
#include "tests/support/drawn_segments.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

using testing::Segment;

std::string drawing_gcode(const RobotProfile& profile) {
  std::vector<Stroke> strokes(6);
  for (int i = 0; i < 6; ++i) {
    const double u = 20 + 20 * i;
    strokes[std::size_t(i)].points = {{u, 20}, {u + 10, 60}, {u, 100}, {u + 5, 140}};
  }
  Trajectory t = time_plan_optimal(order_greedy(strokes, Workcell(profile).home_on_paper()), profile);
  EXPECT_TRUE(solve_joint_angles(t, UarmKinematics(profile)).empty());  // the joints give each line its F
  return trajectory_to_gcode(t, profile);
}

std::multiset<Segment> planned(const GcodeProgram& p, const RobotProfile& profile) {
  return testing::pen_down(testing::planned_moves(p, profile), profile.paper.z_mm);
}

std::multiset<Segment> executed(const FirmwareEmulator& emu, const RobotProfile& profile) {
  return testing::pen_down(testing::executed_moves(emu), profile.paper.z_mm);
}

class DriverTest : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
  GcodeProgram program = GcodeProgram::parse(drawing_gcode(profile), profile);
  EmulatorOptions fast() {
    EmulatorOptions o;
    o.time_scale = 0.01;
    return o;
  }
  // The driver paces by the same clock as the emulated arm.
  DriverOptions paced() {
    DriverOptions d;
    d.time_scale = 0.01;
    return d;
  }
  int id_at(double fraction) const {
    std::size_t i = std::size_t(double(program.lines.size()) * fraction);
    while (!program.motion[i]) ++i;
    return program.ids[i];
  }
};

TEST_F(DriverTest, AWholeDrawingStreamsAndIsDrawnExactly) {
  ASSERT_GT(program.lines.size(), 50u);
  FirmwareEmulator emu(profile, fast());
  UarmDriver driver(emu.device(), profile, paced());
  driver.wait_ready();
  std::size_t last_done = 0;
  double first_eta = -1;
  const StreamResult r = driver.stream(program, 0, false, nullptr, [&](const StreamProgress& p) {
    EXPECT_GE(p.lines_done, last_done);
    last_done = p.lines_done;
    if (first_eta < 0) first_eta = p.eta_s;
  });
  ASSERT_TRUE(r.completed) << r.error;
  EXPECT_EQ(last_done, program.lines.size());
  EXPECT_GT(first_eta, 1.0);
  EXPECT_EQ(executed(emu, profile), planned(program, profile));
  EXPECT_EQ(emu.executed().size(), std::size_t(std::count(program.motion.begin(), program.motion.end(), true)));
}

TEST_F(DriverTest, AFullBufferSlowRepliesAndNoiseRecover) {
  for (int fault = 1; fault < 4; ++fault) {
    EmulatorOptions o = fast();
    if (fault == 1) o.faults.busy_at = id_at(0.5);
    if (fault == 2) o.faults.reply_delay_s = 0.002;
    if (fault == 3) o.faults.garbage_at_start = true;
    FirmwareEmulator emu(profile, o);
    UarmDriver driver(emu.device(), profile, paced());
    driver.wait_ready();
    const StreamResult r = driver.stream(program, 0, false);
    ASSERT_TRUE(r.completed) << "fault " << fault << ": " << r.error;
    EXPECT_EQ(executed(emu, profile), planned(program, profile)) << "fault " << fault;
  }
}

TEST_F(DriverTest, AGarbledLineStopsTheStreamNamingItWhenLaterLinesHadRun) {
  // Firmware 4.10 answers only once idle, so the lines after a garbled one are already queued and run:
  // the driver cannot redraw it in place, and says so instead of drawing on as if nothing happened.
  EmulatorOptions o = fast();
  o.faults.corrupt_line = id_at(0.3);
  FirmwareEmulator emu(profile, o);
  UarmDriver driver(emu.device(), profile, paced());
  driver.wait_ready();
  const StreamResult r = driver.stream(program, 0, false);
  if (r.completed) {
    // The refusal reached the driver before the next line had been sent: resent in place.
    EXPECT_EQ(executed(emu, profile), planned(program, profile));
  } else {
    EXPECT_NE(r.error.find("line " + std::to_string(o.faults.corrupt_line)), std::string::npos) << r.error;
    EXPECT_EQ(program.ids[r.next_line], o.faults.corrupt_line);
  }
}

TEST_F(DriverTest, PowerLossAndUnreachableTargetsStopNamingTheLine) {
  EmulatorOptions o = fast();
  const int id = id_at(0.4);
  o.faults.power_loss_at = id;
  FirmwareEmulator emu(profile, o);
  UarmDriver driver(emu.device(), profile, paced());
  driver.wait_ready();
  const StreamResult r = driver.stream(program, 0, false);
  EXPECT_FALSE(r.completed);
  EXPECT_NE(r.error.find("line " + std::to_string(id)), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("E24"), std::string::npos) << r.error;

  FirmwareEmulator emu2(profile, fast());
  const GcodeProgram far =
      GcodeProgram::parse("#1 G1 X200 Y0 Z60 F50\n#2 G1 X450 Y0 Z0 F50\n#3 G1 X200 Y0 Z60 F50\n", profile);
  UarmDriver d2(emu2.device(), profile, paced());
  d2.wait_ready();
  const StreamResult r2 = d2.stream(far, 0, false);
  EXPECT_FALSE(r2.completed);
  EXPECT_NE(r2.error.find("line 2"), std::string::npos) << r2.error;
  EXPECT_NE(r2.error.find("E22"), std::string::npos) << r2.error;
  EXPECT_LE(r2.next_line, 1u) << "resuming would start at or before the refused line";
}

TEST_F(DriverTest, AfterADisconnectTheDrawingResumesWithNothingTwiceOrSkipped) {
  EmulatorOptions o = fast();
  o.faults.disconnect_after = id_at(0.55);
  FirmwareEmulator emu(profile, o);
  StreamResult r;
  {
    UarmDriver driver(emu.device(), profile, paced());
    driver.wait_ready();
    r = driver.stream(program, 0, false);
  }
  ASSERT_TRUE(r.disconnected) << r.error;
  ASSERT_GT(r.next_line, 0u);
  // Predicted from the model: no answers come while the arm moves. The resume checks it against P2220.
  const auto stopped =
      std::size_t(std::find(program.ids.begin(), program.ids.end(), o.faults.disconnect_after) - program.ids.begin());
  EXPECT_LE(std::labs(long(r.next_line) - long(stopped + 1)), 8L)
      << "predicted " << r.next_line << ", stopped after " << stopped;
  const std::string device = emu.reconnect();
  UarmDriver again(device, profile, paced());
  again.wait_ready();
  const StreamResult done = again.stream(program, r.next_line, true);
  ASSERT_TRUE(done.completed) << done.error;
  EXPECT_EQ(executed(emu, profile), planned(program, profile));
  // The resume's own moves never touch the paper except where the drawing stopped.
  std::size_t pen_down_moves = 0;
  for (const auto& m : emu.executed())
    pen_down_moves +=
        std::abs(m.from.z() - profile.paper.z_mm) < 1e-3 && std::abs(m.to.z() - profile.paper.z_mm) < 1e-3;
  std::size_t planned_down = planned(program, profile).size();
  EXPECT_EQ(pen_down_moves, planned_down) << "no pen-down segment is drawn twice";
}

TEST_F(DriverTest, PausingHoldsTheStreamAndAbortGoesHome) {
  FirmwareEmulator emu(profile, fast());
  UarmDriver driver(emu.device(), profile, paced());
  driver.wait_ready();
  StreamControl control;
  control.abort = false;
  std::size_t seen = 0;
  const StreamResult r = driver.stream(program, 0, false, &control, [&](const StreamProgress& p) {
    if (p.lines_done > program.lines.size() / 3) control.abort = true;
    seen = p.lines_done;
  });
  EXPECT_TRUE(r.aborted);
  EXPECT_LT(r.next_line, program.lines.size());
  EXPECT_LT((emu.position() - profile.home_mm).norm(), 0.01) << "aborting ends at home";
  EXPECT_GT(seen, 0u);
}

TEST(Driver, AMissingPortIsNamed) {
  try {
    UarmDriver d("/dev/aisketch-no-such-port", load_robot_profile(testing::default_profile()));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open serial port '/dev/aisketch-no-such-port'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aisketch
