// Whole-plan benchmark on the AiSketcher paper's sketches: strokes, pen lifts and the estimated
// drawing time split (drawing, travel, lifts) per order mode, as `aisketch plan` computes them.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>

#include "apps/plan_pipeline.hpp"
#include "apps/plan_report.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
std::string fmt(double v, int d = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(d) << v;
  return os.str();
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Plan benchmark on the AiSketcher sketches"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out;
  std::string modes = "greedy,time";
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--modes", modes, "Comma-separated order modes")->capture_default_str();
  app.add_option("--out", out, "Write the Markdown table here");
  CLI11_PARSE(app, argc, argv);

  std::vector<fs::path> sketches;
  for (const std::string sub : {"with_preprocessing", "without_preprocessing", "three_styles"}) {
    const fs::path d = fs::path(shared) / "corpus/aisketcher" / sub;
    if (!fs::exists(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      if (n.find("_final") != std::string::npos || (sub == "three_styles" && n.find('_') != std::string::npos)) sketches.push_back(e.path());
    }
  }
  std::sort(sketches.begin(), sketches.end());
  if (sketches.empty()) {
    std::cerr << "no AiSketcher sketches under " << shared << "/corpus/aisketcher\n";
    return 2;
  }
  PlanOptions options;
  options.profile = load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  std::ostringstream md;
  md << "| order | sketches | strokes | pen lifts | total s | drawing s | travel s | lifts s | plan runtime ms |\n|---|---|---|---|---|---|---|---|---|\n";
  std::stringstream list(modes);
  for (std::string mode; std::getline(list, mode, ',');) {
    options.order.mode = parse_order_mode(mode);
    std::map<std::string, std::vector<double>> f;
    for (const auto& p : sketches) {
      options.input = p.string();
      const PlanOutcome o = run_plan_pipeline(options);
      const auto r = make_plan_report(options, o);
      f["strokes"].push_back(r["strokes"].get<double>());
      f["lifts"].push_back(r["pen_lifts"].get<double>());
      for (const std::string k : {"total", "drawing", "travel", "lifts"}) f["t_" + k].push_back(r["time_s"][k].get<double>());
      f["runtime"].push_back(r["runtime_ms"]["total"].get<double>());
    }
    md << "| " << mode << " | " << sketches.size() << " | " << fmt(median(f["strokes"]), 0) << " | " << fmt(median(f["lifts"]), 0) << " | "
       << fmt(median(f["t_total"])) << " | " << fmt(median(f["t_drawing"])) << " | " << fmt(median(f["t_travel"])) << " | "
       << fmt(median(f["t_lifts"])) << " | " << fmt(median(f["runtime"]), 0) << " |\n";
    std::cerr << mode << " done\n";
  }
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << "# Plan benchmark (medians over the AiSketcher sketches)\n\n" << md.str();
  return 0;
}
