// `aisketch bench` and `aisketch batch`: the CSV/JSON schema, resume after a kill without loss or
// double counting, the per-input ratio computation, sharding under mpirun equal to one process, and
// the bad inputs of the issue.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/corpus/bench_summary.hpp"
#include "apps/corpus/job_runner.hpp"
#include "apps/commands/tradeoff_command.hpp"
#include "core/input_error.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/synthetic_sketches.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

class BenchBatch : public ::testing::Test {
 protected:
  testing::ScratchDir dir{"bench"};
  fs::path corpus() {
    const fs::path c = dir / "corpus";
    if (!fs::exists(c)) {
      fs::create_directories(c / "left");
      fs::create_directories(c / "right");
      // Lines about the pen's width on the paper (0.4 mm/px), as in the AiSketcher sketches.
      for (int i = 0; i < 3; ++i)
        cv::imwrite((c / "left" / ("s" + std::to_string(i) + ".png")).string(),
                    testing::random_line_drawing(uint32_t(i + 1), {320, 400}, 6, 3).image);
      cv::imwrite((c / "right" / "s0.png").string(),
                  testing::random_line_drawing(9, {320, 400}, 6, 3).image);  // same name, other folder
    }
    return c;
  }
  static std::vector<nlohmann::json> rows(const fs::path& f) { return read_rows(f); }
};

TEST_F(BenchBatch, BenchWritesOneRowPerInputAndVariantWithEveryFigure) {
  const fs::path out = dir / "out";
  const auto r = run_aisketch({"bench", corpus().string(), "-o", out.string(), "--variants", "naive,ours", "--set",
                               "order_time_ms=30", "-j", "2", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rs = rows(out / "results.jsonl");
  ASSERT_EQ(rs.size(), 8u);
  std::set<std::string> inputs;
  for (const auto& row : rs) {
    inputs.insert(row["input"].get<std::string>());
    for (const char* key : {"key", "input", "variant", "ok", "strokes", "time_s/on_arm", "time_s/planned",
                            "time_s/planned_drawing", "runtime_ms/total", "peak_rss_mb", "safety/ok"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
    EXPECT_TRUE(row["ok"].get<bool>()) << row.dump();
    EXPECT_GT(row["peak_rss_mb"].get<double>(), 1.0);
  }
  EXPECT_EQ(inputs.size(), 4u) << "the two s0.png stay apart";
  std::ifstream csv(out / "results.csv");
  std::string header, line;
  std::getline(csv, header);
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, 8);
  for (const char* col : {"input", "variant", "time_s/on_arm", "time_s/planned", "peak_rss_mb"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  const std::string md = testing::slurp(out / "summary.md");
  EXPECT_NE(md.find("| naive |"), std::string::npos);
  EXPECT_NE(md.find("| ours |"), std::string::npos);
  for (const char* plot : {"boxplot_total", "breakdown", "runtime_scaling"}) {
    // Drawn by gnuplot from the data and the script beside them.
    EXPECT_GT(fs::file_size(out / (std::string(plot) + ".png")), 1000u) << plot;
    EXPECT_NE(testing::slurp(out / (std::string(plot) + ".svg")).find("<svg"), std::string::npos) << plot;
    const std::string gp = testing::slurp(out / (std::string(plot) + ".gp"));
    for (const char* part : {"set xlabel", "set ylabel", "title", "plot "})
      EXPECT_NE(gp.find(part), std::string::npos) << plot << ": " << part;
    EXPECT_NE(gp.find(std::string(plot) + ".csv"), std::string::npos) << plot;
    EXPECT_TRUE(fs::exists(out / (std::string(plot) + ".csv"))) << plot;
  }
  const std::string boxes = testing::slurp(out / "boxplot_total.csv");
  EXPECT_NE(boxes.find("\"naive\""), std::string::npos) << boxes;
  EXPECT_NE(boxes.find("\"ours\""), std::string::npos) << boxes;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["ratio_vs_baseline"]["naive"]["median"].get<double>(), 1.0);
  EXPECT_LT(j["ratio_vs_baseline"]["ours"]["median"].get<double>(), 1.0);
}

TEST_F(BenchBatch, AKilledBenchResumesWithoutLossOrDoubleCounting) {
  const fs::path out = dir / "resume";
  const std::vector<std::string> args = {"bench", corpus().string(), "-o", out.string(), "--variants", "greedy", "-q"};
  ASSERT_EQ(run_aisketch(args).exit_code, 0);
  auto first = rows(out / "results.jsonl");
  ASSERT_EQ(first.size(), 4u);
  // Simulate a kill: two rows never written, the last one torn in half.
  {
    std::ofstream f(out / "results.jsonl", std::ios::trunc);
    f << first[0].dump() << "\n" << first[1].dump() << "\n" << first[2].dump().substr(0, 20);
  }
  const auto r = run_aisketch({"bench", corpus().string(), "-o", out.string(), "--variants", "greedy"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resuming: 2 of 4 already done"), std::string::npos) << r.err;
  const auto again = rows(out / "results.jsonl");
  ASSERT_EQ(again.size(), 4u);
  std::set<std::string> keys;
  for (const auto& row : again) keys.insert(row["key"].get<std::string>());
  EXPECT_EQ(keys.size(), 4u);
  EXPECT_EQ(again[0]["wall_ms"], first[0]["wall_ms"]) << "rows already done are kept, not recomputed";
}

TEST(BenchSummary, RatiosAreComputedPerInputOverInputsBothPlanned) {
  auto row = [](const std::string& in, const std::string& v, double t, bool ok = true) {
    return nlohmann::json{{"input", in}, {"variant", v}, {"ok", ok}, {"time_s/on_arm", t}};
  };
  const std::vector<nlohmann::json> rows = {row("a", "base", 100), row("a", "new", 50),
                                            row("b", "base", 10),  row("b", "new", 8),
                                            row("c", "base", 40),  row("c", "new", 1, false),  // failed: left out
                                            row("d", "new", 1)};                               // no baseline: left out
  const RatioStats r = per_input_ratio(rows, "new", "base");
  EXPECT_EQ(r.inputs, 2u);
  EXPECT_DOUBLE_EQ(r.median, 0.65);  // per input 0.5 and 0.8, not the ratio of medians
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(per_input_ratio(rows, "base", "base").median, 1.0);
}

TEST_F(BenchBatch, BatchRecordsFailuresGoesOnAndSkipsWhatIsDone) {
  const fs::path c = corpus();
  std::ofstream(c / "left" / "broken.png") << "not an image";
  const fs::path out = dir / "batch";
  const auto r =
      run_aisketch({"batch", c.string(), "-o", out.string(), "-j", "2", "--order", "greedy", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["inputs"], 5);
  EXPECT_EQ(j["failed"], 1);
  const auto rs = rows(out / "batch.jsonl");
  ASSERT_EQ(rs.size(), 5u);
  for (const auto& row : rs) {
    if (row["input"].get<std::string>().find("broken") != std::string::npos) {
      EXPECT_FALSE(row["ok"].get<bool>());
      EXPECT_NE(row["error"].get<std::string>().find("not a PNG"), std::string::npos);
    } else {
      EXPECT_TRUE(fs::exists(out / row["output"].get<std::string>() / "drawing.gcode")) << row.dump();
    }
  }
  fs::remove(out / "batch.jsonl");  // even without the index, finished outputs are not redone
  const auto again = nlohmann::json::parse(
      run_aisketch({"batch", c.string(), "-o", out.string(), "--order", "greedy", "--json", "-q"}).out);
  EXPECT_EQ(again["skipped"], 4);
}

TEST_F(BenchBatch, MpirunShardsGiveTheSameResultAsOneProcess) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun (openmpi-bin) is not installed";
  const fs::path c = corpus(), single = dir / "single", shards = dir / "mpi";
  ASSERT_EQ(run_aisketch({"batch", c.string(), "-o", single.string(), "--order", "greedy", "-q"}).exit_code, 0);
  const std::string cmd = "mpirun --allow-run-as-root --oversubscribe -n 2 " +
                          testing::shell_quote(testing::aisketch_binary()) + " batch " +
                          testing::shell_quote(c.string()) + " -o " + testing::shell_quote(shards.string()) +
                          " --order greedy -q >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  auto a = rows(single / "batch.jsonl"), b = rows(shards / "batch.jsonl");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i].erase("peak_rss_mb");
    b[i].erase("peak_rss_mb");
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(testing::slurp(single / a[i]["output"].get<std::string>() / "drawing.gcode"),
              testing::slurp(shards / b[i]["output"].get<std::string>() / "drawing.gcode"));
  }
}

TEST(Tradeoff, SweepsAndTheParetoFront) {
  const auto [key, values] = parse_sweep("detail=0.1:0.5:5");
  EXPECT_EQ(key, "detail");
  ASSERT_EQ(values.size(), 5u);
  EXPECT_DOUBLE_EQ(values.front(), 0.1);
  EXPECT_DOUBLE_EQ(values.back(), 0.5);
  EXPECT_EQ(parse_sweep("min_stroke_mm=0,1,4").second, (std::vector<double>{0, 1, 4}));
  EXPECT_EQ(parse_sweep("detail=0.2:0.2:1").second.size(), 1u);
  for (const std::string bad :
       {"detail=0.5:0.1:4", "detail=0.1:0.5:0", "detail=0.2:0.2:3", "detail=", "detail=a:b:c", "=1"}) {
    EXPECT_THROW(parse_sweep(bad), InputError) << bad;
  }
  // (time, F): 0 and 2 are the front; 1 is dominated by 0; 3 by 2; 4 ties 2 and is dominated by nobody strictly better.
  const std::vector<std::pair<double, double>> p = {{10, 0.9}, {12, 0.85}, {20, 0.95}, {25, 0.94}, {20, 0.95}};
  EXPECT_EQ(pareto_front(p), (std::vector<std::size_t>{0, 2, 4}));
}

// Without gnuplot the plots' data and scripts are still written, and the run says so once.
TEST_F(BenchBatch, WithoutGnuplotTheDataAndScriptsAreWrittenWithOneWarning) {
  const fs::path out = dir / "no-gnuplot";
  const auto r = run_aisketch({"bench", (corpus() / "left").string(), "-o", out.string(), "--variants", "ours", "--set",
                               "order_time_ms=30", "-q"},
                              {"AISKETCH_GNUPLOT=" + (dir / "absent-gnuplot").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t warnings = 0;
  for (std::size_t at = r.err.find("gnuplot is not installed"); at != std::string::npos;
       at = r.err.find("gnuplot is not installed", at + 1))
    ++warnings;
  EXPECT_EQ(warnings, 1u) << r.err;
  for (const char* plot : {"boxplot_total", "breakdown", "runtime_scaling"}) {
    EXPECT_TRUE(fs::exists(out / (std::string(plot) + ".gp"))) << plot;
    EXPECT_TRUE(fs::exists(out / (std::string(plot) + ".csv"))) << plot;
    EXPECT_FALSE(fs::exists(out / (std::string(plot) + ".png"))) << plot;
  }
  EXPECT_TRUE(fs::exists(out / "summary.md"));
}

TEST_F(BenchBatch, TradeoffPlotsTimeAgainstFidelity) {
  const fs::path out = dir / "trade";
  const auto r = run_aisketch(
      {"tradeoff", (corpus() / "left").string(), "-o", out.string(), "--sweep", "min_stroke_mm=0,50", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_GT(j[0]["f_score"].get<double>(), j[1]["f_score"].get<double>()) << "dropping strokes under 50 mm loses ink";
  EXPECT_GE(j[0]["time_s"].get<double>(), j[1]["time_s"].get<double>());
  EXPECT_TRUE(fs::exists(out / "pareto.png"));
  EXPECT_TRUE(fs::exists(out / "pareto.svg"));
  for (const char* data : {"pareto.gp", "pareto_portraits.csv", "pareto_settings.csv", "pareto_front.csv"})
    EXPECT_TRUE(fs::exists(out / data)) << data;
  EXPECT_EQ(rows(out / "results.jsonl").size(), 6u);
  const auto empty = run_aisketch(
      {"tradeoff", (corpus() / "left").string(), "-o", (dir / "t2").string(), "--sweep", "detail=0.5:0.1:3"});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("empty"), std::string::npos) << empty.err;
}

TEST_F(BenchBatch, BadRunsAreRefusedWithAReason) {
  fs::create_directories(dir / "empty");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"bench", (dir / "empty").string(), "-o", (dir / "o1").string()}, "holds no image inputs"},
      {{"batch", (dir / "missing").string(), "-o", (dir / "o2").string()}, "neither a file nor a folder"},
      {{"bench", corpus().string(), "-o", (dir / "o3").string(), "--set", "colour=red"}, "unknown key 'colour'"},
      {{"bench", corpus().string(), "-o", (dir / "o4").string(), "--variants", "fastest"}, "unknown variant 'fastest'"},
      {{"bench", corpus().string(), "-o", (dir / "o5").string(), "--set", "profile.paper.z_mmm=3"}, "no field"},
      {{"bench", corpus().string(), "-o", (dir / "o6").string(), "--baseline", "ours", "--variants", "naive"},
       "--baseline"},
  };
  for (const auto& [args, reason] : cases) {
    const auto r = run_aisketch(args);
    EXPECT_EQ(r.exit_code, 2) << args[1] << " " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace aisketch
