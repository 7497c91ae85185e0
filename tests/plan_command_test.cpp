// `aisketch plan` end to end through the real binary: all five outputs and their agreement, every
// kind of bad input refused with one line and nothing written, exit code 3 outside the limits, and a
// sketch → plan.svg → plan round trip that keeps every stroke.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/pipeline/output_dir.hpp"
#include "io/svg_reader.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/synthetic_sketches.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

std::vector<std::string> files_in(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

int count_lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

class PlanCommand : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("plan");
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  }
  std::string write_image(const std::string& name, const cv::Mat& img) {
    EXPECT_TRUE(cv::imwrite((dir / name).string(), img));
    return (dir / name).string();
  }
  // A refused input: exit 2, one "error:" line, the output folder left as it was.
  void expect_refused(const std::string& input, const std::string& reason) {
    const fs::path out = dir / "refused";
    fs::create_directories(out);
    std::ofstream(out / "keep.txt") << "user data";
    const auto r = run_aisketch({"plan", input, "-o", out.string(), "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << input << ": " << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(files_in(out), std::vector<std::string>{"keep.txt"});
    EXPECT_EQ(testing::slurp(out / "keep.txt"), "user data");
  }
};

TEST_F(PlanCommand, WritesAgreeingOutputsWhoseTrajectoryIsTheArmsMotion) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const fs::path out = dir / "out";
  const auto r = run_aisketch({"plan", sketch, "-o", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(files_in(out), (std::vector<std::string>{"drawing.gcode", "plan.svg", "planned_trajectory.json",
                                                     "preview.png", "report.json", "trajectory.json"}));
  const auto report = nlohmann::json::parse(testing::slurp(out / "report.json"));
  const auto traj = nlohmann::json::parse(testing::slurp(out / "trajectory.json"));
  const auto planned = nlohmann::json::parse(testing::slurp(out / "planned_trajectory.json"));
  EXPECT_GT(report["strokes"].get<int>(), 10);  // a real drawing (20 strokes since the pen-down joins)
  EXPECT_EQ(report["pen_lifts"], report["strokes"]);
  EXPECT_TRUE(report["limits"]["ok"].get<bool>());
  const auto& t = report["time_s"];
  EXPECT_EQ(t["on_arm_clock"], "firmware");
  EXPECT_EQ(report["trajectory_clock"], "firmware");
  EXPECT_NEAR(t["planned"].get<double>(),
              t["planned_drawing"].get<double>() + t["planned_travel"].get<double>() + t["planned_lifts"].get<double>(),
              1e-6);
  // trajectory.json is the arm's motion and ends when the arm ends; the planner's own trajectory is
  // planned_trajectory.json, and its time is time_s.planned.
  EXPECT_NEAR(traj["samples"].back()[0].get<double>(), t["on_arm"].get<double>(), 0.01 * t["on_arm"].get<double>());
  EXPECT_NEAR(t["planned"].get<double>(), planned["samples"].back()[0].get<double>(), 1e-3);
  EXPECT_EQ(report["trajectory_samples"].get<std::size_t>(), planned["samples"].size());
  EXPECT_TRUE(report["safety"]["arm_motion"]["ok"].get<bool>()) << report["safety"]["arm_motion"];
  // The arm's motion reaches the G-code's waypoints: as many line ends as the planned trajectory has.
  std::size_t arm_waypoints = 0, planned_waypoints = 0;
  for (const auto& row : traj["samples"]) arm_waypoints += row[9].get<int>();
  for (const auto& row : planned["samples"]) planned_waypoints += row[9].get<int>();
  EXPECT_GE(arm_waypoints + 5, planned_waypoints);
  EXPECT_GT(arm_waypoints, std::size_t(report["strokes"].get<int>()));
  EXPECT_GT(report["pen_down_mm"].get<double>(), 500);
  // The arm's time and the least it could take for these strokes in any order (robot/firmware_time_bound).
  const double on_arm = t["on_arm"].get<double>(), floor = t["on_arm_lower_bound"].get<double>();
  EXPECT_GT(floor, 0.5 * on_arm);
  EXPECT_LE(floor, on_arm);
  const auto& lb = report["firmware_estimate"]["lower_bound"];
  EXPECT_NEAR(lb["pen_down_s"].get<double>() + lb["pen_up_s"].get<double>(), floor, 1e-9);
  EXPECT_NEAR(lb["ratio"].get<double>(), on_arm / floor, 1e-9);
  for (const std::string stage : {"read", "extract", "order", "time", "check", "write"})
    EXPECT_TRUE(report["runtime_ms"].contains(stage)) << stage;
  // plan.svg: one path per stroke; the preview is a real image of the paper.
  const std::string svg = testing::slurp(out / "plan.svg");
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  EXPECT_EQ(paths, report["strokes"].get<std::size_t>());
  EXPECT_NE(svg.find("width=\"160mm\""), std::string::npos);
  const cv::Mat preview = cv::imread((out / "preview.png").string());
  EXPECT_EQ(preview.cols, 800);
  EXPECT_NE(testing::slurp(out / "drawing.gcode").find("#1 M2400 S3"), std::string::npos);
  EXPECT_NE(r.out.find("results in"), std::string::npos);
}

// --trajectory waypoints keeps the G-code's points only (a huge drawing's file stays small), none
// writes no file and removes a stale one, and anything else is refused naming the choices.
TEST_F(PlanCommand, TrajectoryDetailBoundsTheTrajectoryFile) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const fs::path full = dir / "full", sparse = dir / "sparse";
  ASSERT_EQ(run_aisketch({"plan", sketch, "-o", full.string(), "-q"}).exit_code, 0);
  const auto r = run_aisketch({"plan", sketch, "-o", sparse.string(), "--trajectory", "waypoints", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  const auto all = nlohmann::json::parse(testing::slurp(full / "trajectory.json"));
  const auto some = nlohmann::json::parse(testing::slurp(sparse / "trajectory.json"));
  EXPECT_EQ(all["samples_kept"], "full");
  EXPECT_EQ(some["samples_kept"], "waypoints");
  const std::size_t samples = report["trajectory_samples"].get<std::size_t>();
  EXPECT_LT(some["samples"].size() * 3, samples) << "the planned trajectory has " << samples << " samples";
  EXPECT_GT(some["samples"].size(), report["strokes"].get<std::size_t>());
  bool all_waypoints = true;
  for (const auto& row : some["samples"]) all_waypoints = all_waypoints && row[9].get<int>() == 1;
  EXPECT_TRUE(all_waypoints);
  EXPECT_NEAR(some["duration_s"].get<double>(), report["time_s"]["on_arm"].get<double>(), 1e-3);
  EXPECT_NEAR(some["samples"].back()[0].get<double>(), report["time_s"]["on_arm"].get<double>(), 1e-3)
      << "the last point is the end";
  EXPECT_TRUE(fs::exists(sparse / "drawing.gcode"));

  const auto none = run_aisketch({"plan", sketch, "-o", full.string(), "--trajectory", "none", "--json", "-q"});
  ASSERT_EQ(none.exit_code, 0) << none.err;
  EXPECT_FALSE(fs::exists(full / "trajectory.json")) << "the earlier run's file is stale and goes";
  const auto outputs = nlohmann::json::parse(none.out)["outputs"];
  EXPECT_EQ(std::find(outputs.begin(), outputs.end(), "trajectory.json"), outputs.end());

  const auto bad = run_aisketch({"plan", sketch, "-o", (dir / "bad").string(), "--trajectory", "some", "-q"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'full', 'waypoints' or 'none'"), std::string::npos) << bad.err;
}

TEST_F(PlanCommand, ATimeBudgetDropsTheLeastImportantStrokesUntilTheDrawingFits) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const auto full = run_aisketch({"plan", sketch, "-o", (dir / "full").string(), "--json", "-q"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const auto f = nlohmann::json::parse(full.out);
  EXPECT_FALSE(f.contains("time_budget"));
  const double arm_s = f["time_s"]["on_arm"].get<double>();
  for (const double share : {2.0, 0.6, 0.3}) {
    const double budget = share * arm_s;
    const auto r = run_aisketch(
        {"plan", sketch, "-o", (dir / "budget").string(), "--time-budget", std::to_string(budget), "--json", "-q"});
    ASSERT_EQ(r.exit_code, 0) << share << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& b = j["time_budget"];
    EXPECT_TRUE(b["met"].get<bool>()) << b;
    EXPECT_LE(b["on_arm_s"].get<double>(), budget + 1e-6) << b;
    EXPECT_NEAR(b["on_arm_s"].get<double>(), j["time_s"]["on_arm"].get<double>(), 1e-6)
        << "the budget holds for the time on the arm the report gives";
    EXPECT_EQ(b["strokes_kept"].get<int>(), j["strokes"].get<int>());
    if (share >= 1)
      EXPECT_EQ(b["strokes_dropped"].get<int>(), 0) << b;
    else
      EXPECT_GT(b["strokes_dropped"].get<int>(), 0) << b;
    EXPECT_EQ(b["essential"].get<int>(), 0) << "a plain sketch has no facial features";
  }
  // A budget that leaves nothing to draw is refused (limits: exit 3) and names what the best stroke takes.
  const auto tiny = run_aisketch({"plan", sketch, "-o", (dir / "tiny").string(), "--time-budget", "0.01", "-q"});
  EXPECT_EQ(tiny.exit_code, 3) << tiny.err;
  EXPECT_NE(tiny.err.find("leaves nothing to draw"), std::string::npos) << tiny.err;
  EXPECT_FALSE(fs::exists(dir / "tiny" / "drawing.gcode"));
  EXPECT_EQ(run_aisketch({"plan", sketch, "-o", (dir / "neg").string(), "--time-budget", "-5", "-q"}).exit_code, 2);
}

// The pen's width from the command line: a finer pen draws the same sketch with more pen-down length
// (a dark patch takes more passes), and the report says which pen was planned for.
// "[k/N] stage" lines on stderr: numbered 1, 2, ... and ending at N, with and without a time budget.
TEST_F(PlanCommand, StagesAreCountedToTheirTotal) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--time-budget", "600"}}) {
    std::vector<std::string> args = {"plan", sketch, "-o", (dir / "staged").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_aisketch(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(r.err);
    std::string line;
    int k = 0, n = 0;
    while (std::getline(lines, line)) {
      int a = 0, b = 0;
      if (std::sscanf(line.c_str(), "[%d/%d]", &a, &b) != 2) continue;
      EXPECT_EQ(a, ++k) << line;
      n = b;
    }
    EXPECT_GT(k, 5) << r.err;
    EXPECT_EQ(k, n) << r.err;
  }
}

// The pipeline records every mode it ran otherwise than asked: a raster has no file order.
TEST_F(PlanCommand, EveryModeRewriteIsRecorded) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const auto asked = run_aisketch(
      {"plan", sketch, "-o", (dir / "file").string(), "--order", "file", "--json", "-q", "--trajectory", "none"});
  ASSERT_EQ(asked.exit_code, 0) << asked.err;
  const auto rewrites = nlohmann::json::parse(asked.out)["mode_rewrites"];
  ASSERT_EQ(rewrites.size(), 1u) << rewrites;
  EXPECT_NE(rewrites[0].get<std::string>().find("order: file -> paper"), std::string::npos) << rewrites;
  const auto plain =
      run_aisketch({"plan", sketch, "-o", (dir / "time").string(), "--json", "-q", "--trajectory", "none"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(nlohmann::json::parse(plain.out)["mode_rewrites"].empty());
}

TEST_F(PlanCommand, PenWidthOverridesTheProfilesPen) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const auto standard =
      run_aisketch({"plan", sketch, "-o", (dir / "std").string(), "--json", "-q", "--trajectory", "none"});
  const auto fine = run_aisketch(
      {"plan", sketch, "-o", (dir / "fine").string(), "--json", "-q", "--trajectory", "none", "--pen-width", "0.5"});
  ASSERT_EQ(standard.exit_code, 0) << standard.err;
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const auto a = nlohmann::json::parse(standard.out), b = nlohmann::json::parse(fine.out);
  EXPECT_DOUBLE_EQ(a["pen_width_mm"].get<double>(), 1.2) << "the default profile's marker";
  EXPECT_DOUBLE_EQ(b["pen_width_mm"].get<double>(), 0.5);
  EXPECT_GT(b["pen_down_mm"].get<double>(), a["pen_down_mm"].get<double>());
  for (const std::string bad : {"0", "9", "thin"}) {
    const auto r = run_aisketch({"plan", sketch, "-o", (dir / "bad").string(), "-q", "--pen-width", bad});
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--pen-width"), std::string::npos) << r.err;
  }
}

// A named pen (data/pens.json) plans at its width, like the same --pen-width; an unknown one or two
// pens at once are refused with exit code 2 and one line naming the flag.
TEST_F(PlanCommand, NamedPensPlanAtTheirWidth) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const auto named = run_aisketch(
      {"plan", sketch, "-o", (dir / "brush").string(), "--json", "-q", "--trajectory", "none", "--pen", "brush"});
  const auto width = run_aisketch(
      {"plan", sketch, "-o", (dir / "two").string(), "--json", "-q", "--trajectory", "none", "--pen-width", "2"});
  ASSERT_EQ(named.exit_code, 0) << named.err;
  ASSERT_EQ(width.exit_code, 0) << width.err;
  const auto a = nlohmann::json::parse(named.out), b = nlohmann::json::parse(width.out);
  EXPECT_DOUBLE_EQ(a["pen_width_mm"].get<double>(), 2.0);
  // The same plan as --pen-width 2, up to the rounding of sums taken in another order.
  EXPECT_NEAR(a["pen_down_mm"].get<double>(), b["pen_down_mm"].get<double>(), 1e-9 * b["pen_down_mm"].get<double>());
  const auto unknown = run_aisketch({"plan", sketch, "-o", (dir / "bad").string(), "-q", "--pen", "crayon"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("--pen: unknown pen 'crayon'"), std::string::npos) << unknown.err;
  const auto both =
      run_aisketch({"plan", sketch, "-o", (dir / "bad").string(), "-q", "--pen", "brush", "--pen-width", "1"});
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("two pens"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(dir / "bad" / "drawing.gcode"));
}

TEST_F(PlanCommand, CleanupMergesDoubledLinesAndBridgesBrokenOnesAndSaysSo) {
  // A line drawn twice side by side (2 mm apart on the paper) and a line broken by a small gap.
  cv::Mat sketch(400, 400, CV_8UC1, cv::Scalar(255));
  cv::line(sketch, {60, 100}, {340, 100}, 0, 2);
  cv::line(sketch, {70, 105}, {330, 105}, 0, 2);
  cv::line(sketch, {60, 250}, {195, 250}, 0, 2);
  cv::line(sketch, {202, 251}, {340, 251}, 0, 2);
  const std::string path = write_image("doubled.png", sketch);
  auto plan = [&](const std::string& mode) {
    const auto r = run_aisketch(
        {"plan", path, "-o", (dir / mode).string(), "--json", "-q", "--trajectory", "none", "--cleanup", mode});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto none = plan("none"), all = plan("all"), merge = plan("merge"), bridge = plan("bridge");
  EXPECT_EQ(none["strokes"], 4);
  EXPECT_EQ(none["cleanup"]["mode"], "none");
  EXPECT_EQ(none["cleanup"]["merges"], 0);
  EXPECT_EQ(merge["cleanup"]["merges"], 1);
  EXPECT_EQ(merge["cleanup"]["bridges"], 0);
  EXPECT_EQ(merge["strokes"], 3);
  EXPECT_EQ(bridge["cleanup"]["bridges"], 1);
  EXPECT_EQ(bridge["strokes"], 3);
  EXPECT_EQ(all["strokes"], 2);
  EXPECT_EQ(all["cleanup"]["strokes_before"], 4);
  EXPECT_EQ(all["cleanup"]["strokes_after"], 2);
  EXPECT_LT(all["time_s"]["on_arm"].get<double>(), none["time_s"]["on_arm"].get<double>());
  // The default on a plain sketch: bridged and fitted, not merged (an artist's close lines are meant).
  const auto automatic = plan("auto");
  EXPECT_EQ(automatic["cleanup"]["steps"], "bridge+fit");
  EXPECT_EQ(automatic["cleanup"]["merges"], 0);
  EXPECT_EQ(automatic["strokes"], 3);
  const auto r = run_aisketch({"plan", path, "-o", (dir / "bad").string(), "-q", "--cleanup", "tidy"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cleanup must be 'none', 'merge', 'bridge', 'fit', 'bridge+fit', 'all' or 'auto', not 'tidy'"),
            std::string::npos)
      << r.err;
}

TEST_F(PlanCommand, JsonFlagPrintsTheReport) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait(256, 320));
  const auto r = run_aisketch({"plan", sketch, "-o", (dir / "out").string(), "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input_kind"], "raster");
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(PlanCommand, HelpAndUsageErrors) {
  auto r = run_aisketch({"plan", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--output"), std::string::npos);
  r = run_aisketch({"plan"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_aisketch({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(PlanCommand, BadInputsAreRefusedAndNothingIsWritten) {
  std::vector<uchar> png;
  cv::imencode(".png", testing::synthetic_portrait(128, 160), png);
  const std::string png_bytes(png.begin(), png.end());
  expect_refused((dir / "nope.png").string(), "cannot read");
  expect_refused(write("empty.png", ""), "empty");
  expect_refused(write("cut.png", png_bytes.substr(0, png_bytes.size() / 2)), "truncated");
  expect_refused(write("notes.png", "just some text\n"), "not a PNG");
  expect_refused(write_image("huge.png", cv::Mat(7500, 7000, CV_8UC1, cv::Scalar(255))), "megapixels");
  expect_refused(write_image("black.png", cv::Mat(100, 100, CV_8UC1, cv::Scalar(0))), "all ink");
  expect_refused(
      write("nan.svg",
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\"><path d=\"M 0 0 L nan 3\"/></svg>"),
      "not finite");
  expect_refused(write("huge.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 L 1e12 3\"/></svg>"),
                 "beyond");
  expect_refused(write("broken.svg", "<svg><path d=\"M 0 0\""), "XML");
  expect_refused(write("html.svg", "<html></html>"), "<svg>");
}

TEST_F(PlanCommand, UnwritableOutputFolderIsRefused) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait(128, 160));
  const std::string file = write("a-file", "x");
  const auto r = run_aisketch({"plan", sketch, "-o", file + "/sub", "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1);
}

TEST_F(PlanCommand, AllWhiteSketchGivesAnEmptyPlanWithAWarning) {
  const std::string sketch = write_image("white.png", cv::Mat(100, 100, CV_8UC1, cv::Scalar(255)));
  const fs::path out = dir / "out";
  const auto r = run_aisketch({"plan", sketch, "-o", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the sketch has no ink"), std::string::npos) << r.err;
  const auto report = nlohmann::json::parse(testing::slurp(out / "report.json"));
  EXPECT_EQ(report["strokes"], 0);
  EXPECT_EQ(report["warnings"].size(), 1u);
  EXPECT_TRUE(fs::exists(out / "drawing.gcode"));
}

TEST_F(PlanCommand, APaperPartlyOutOfReachIsRefusedNamingTheCorner) {
  auto profile = nlohmann::json::parse(testing::slurp(testing::default_profile()));
  profile["paper"]["x_mm"] = {250.0, 410.0};  // the far edge lies beyond the arm's reach
  const std::string robot = write("far.json", profile.dump());
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait(128, 160));
  const fs::path out = dir / "out";
  const auto r = run_aisketch({"plan", sketch, "-o", out.string(), "--robot", robot, "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("paper corner top-left (x 410, y 80, z 0) is out of reach"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(PlanCommand, BadRobotProfileNamesTheField) {
  auto profile = nlohmann::json::parse(testing::slurp(testing::default_profile()));
  profile["geometry"].erase("upper_arm_mm");
  const std::string robot = write("bad.json", profile.dump());
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait(128, 160));
  const auto r = run_aisketch({"plan", sketch, "-o", (dir / "out").string(), "--robot", robot, "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("geometry.upper_arm_mm"), std::string::npos) << r.err;
}

// Strokes as direction-free point lists, for comparing plans.
std::vector<std::vector<Vec2>> canonical(std::vector<Stroke> strokes) {
  std::vector<std::vector<Vec2>> out;
  for (auto& s : strokes) {
    auto p = s.points;
    if (s.closed) {
      auto it = std::min_element(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
      });
      std::rotate(p.begin(), it, p.end());
      if (p.size() > 2 && (p[1].x() > p.back().x() || (p[1].x() == p.back().x() && p[1].y() > p.back().y())))
        std::reverse(p.begin() + 1, p.end());
    } else if (p.size() > 1 &&
               (p.back().x() < p.front().x() || (p.back().x() == p.front().x() && p.back().y() < p.front().y()))) {
      std::reverse(p.begin(), p.end());
    }
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end(), [](const Vec2& x, const Vec2& y) {
      return x.x() < y.x() || (x.x() == y.x() && x.y() < y.y());
    });
  });
  return out;
}

TEST_F(PlanCommand, SketchToSvgToPlanKeepsEveryStroke) {
  const std::string sketch = write_image("portrait.png", testing::synthetic_portrait());
  const fs::path first = dir / "first", second = dir / "second";
  ASSERT_EQ(run_aisketch({"plan", sketch, "-o", first.string(), "--quiet"}).exit_code, 0);
  const auto r = run_aisketch({"plan", (first / "plan.svg").string(), "-o", second.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = canonical(read_svg((first / "plan.svg").string()).strokes);
  const auto b = canonical(read_svg((second / "plan.svg").string()).strokes);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << i;
    for (std::size_t k = 0; k < a[i].size(); ++k) EXPECT_LT((a[i][k] - b[i][k]).norm(), 1e-3);
  }
  const auto ra = nlohmann::json::parse(testing::slurp(first / "report.json"));
  const auto rb = nlohmann::json::parse(testing::slurp(second / "report.json"));
  EXPECT_EQ(ra["strokes"], rb["strokes"]);
  EXPECT_NEAR(ra["pen_down_mm"].get<double>(), rb["pen_down_mm"].get<double>(), 0.05);
}

}  // namespace
}  // namespace aisketch

namespace aisketch {
namespace {

// A refused plan must not leave an earlier run's G-code beside a report that says none was written.
TEST(OutputDirTest, DiscardedFilesGoAtCommitAndOnlyThen) {
  const fs::path dir = testing::temp_dir("outdir");
  std::ofstream(dir / "drawing.gcode") << "old";
  {
    OutputDir out(dir);
    out.write("report.json", "{}");
    out.discard("drawing.gcode");
    out.discard("never-there.txt");
  }  // not committed: the old file stays, the new one never appears
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"drawing.gcode"});
  {
    OutputDir out(dir);
    out.write("report.json", "{}");
    out.discard("drawing.gcode");
    out.commit();
  }
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"report.json"});
  fs::remove_all(dir);
}

TEST(StrokesCommand, WritesStrokesAndAFidelityOverlay) {
  const auto dir = testing::temp_dir("strokes");
  const std::string sketch = (dir / "portrait.png").string();
  ASSERT_TRUE(cv::imwrite(sketch, testing::synthetic_portrait()));
  const auto out = dir / "out";
  const auto r = testing::run_aisketch({"strokes", sketch, "-o", out.string(), "--json", "--brush", "0.6"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto report = nlohmann::json::parse(r.out);
  EXPECT_GT(report["fidelity"]["recall"].get<double>(), 0.8);
  EXPECT_GT(report["fidelity"]["precision"].get<double>(), 0.8);
  const auto file = nlohmann::json::parse(testing::slurp(out / "strokes.json"));
  EXPECT_EQ(file["strokes"].size(), report["strokes"].get<std::size_t>());
  const cv::Mat overlay = cv::imread((out / "overlay.png").string());
  EXPECT_EQ(overlay.cols, 512);
  // The paper extractor draws one stroke per branch of the thinned graph, so never fewer strokes
  // than the trail cover of the same graph (both as extracted: the clean-up's bridges join either's
  // pieces); the default also fills the thick ink they both miss.
  const auto paper = testing::run_aisketch({"strokes", sketch, "-o", (dir / "paper").string(), "--json", "--extractor",
                                            "paper", "--brush", "0.6", "--cleanup", "none"});
  const auto thinning = testing::run_aisketch({"strokes", sketch, "-o", (dir / "thinning").string(), "--json",
                                               "--extractor", "thinning", "--brush", "0.6", "--cleanup", "none"});
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  ASSERT_EQ(thinning.exit_code, 0) << thinning.err;
  const auto p = nlohmann::json::parse(paper.out), t = nlohmann::json::parse(thinning.out);
  EXPECT_GE(p["strokes"].get<int>(), t["strokes"].get<int>());
  EXPECT_GT(report["fidelity"]["recall"].get<double>(), t["fidelity"]["recall"].get<double>());
  const auto bad = testing::run_aisketch({"strokes", (dir / "missing.png").string(), "-o", out.string()});
  EXPECT_EQ(bad.exit_code, 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace aisketch
