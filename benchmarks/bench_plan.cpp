// Whole-plan benchmark on the AiSketcher paper's sketches: the planner's own time split (drawing,
// travel, lifts) of naive, greedy and our planner as `aisketch plan` computes it, against its lower
// bound, with per-sketch ratios; then the time on the arm (the firmware 4.10 model with its CPU, the
// time a user reads) against the arm's lower bound (report.json time_s.on_arm_lower_bound,
// robot/firmware/firmware_time_bound.hpp), and the planning time against issue 41's 250 ms.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>

#include "apps/corpus/corpus_files.hpp"
#include "apps/pipeline/plan_outputs.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/plan_report.hpp"
#include "apps/corpus/plan_variants.hpp"
#include "benchmarks/report_format.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

int main(int argc, char** argv) {
  CLI::App app{"Plan benchmark on the AiSketcher sketches"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out;
  std::string modes = "naive,greedy,ours";
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--variants", modes,
                 "Variants as for `aisketch bench` (apps/corpus/plan_variants.hpp): naive (paper extractor and order, "
                 "trapezoid), greedy "
                 "(paper extractor, greedy order, trapezoid), ours (trail cover, time order, optimal timing), each "
                 "with :key=value settings")
      ->capture_default_str();
  app.add_option("--out", out, "Write the Markdown table here");
  CLI11_PARSE(app, argc, argv);

  const std::vector<fs::path> sketches = aisketcher_sketches(shared);
  if (sketches.empty()) {
    std::cerr << "no AiSketcher sketches under " << shared << "/corpus/aisketcher\n";
    return 2;
  }
  std::vector<Variant> variants;
  try {
    variants = parse_variants(modes, {});
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  std::ostringstream md;
  md << "## The planner's own time (time_s.planned)\n\n"
        "| variant | sketches | strokes | total s | drawing s | travel s | lifts s | lower bound s | total / bound | "
        "vs naive | vs greedy | plan runtime ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream arm;
  arm << "## On the arm (firmware 4.10 with its CPU)\n\n"
         "| variant | on the arm s | arm's lower bound s | on the arm / bound | pen-down part | pen-up part | planning "
         "ms (plan, no write) | planning ms, max |\n"
         "|---|---|---|---|---|---|---|---|\n";
  double ours_ratio = 0, ours_runtime = 0;
  std::map<std::string, std::vector<double>> totals;
  for (const Variant& variant : variants) {
    const std::string& mode = variant.label;
    std::map<std::string, std::vector<double>> f;
    for (const auto& p : sketches) {
      const PlanOptions options = plan_options_from(variant.flags, p.string());
      const PlanOutcome o = run_plan_pipeline(options);
      const auto r = make_plan_report(options, o);
      f["strokes"].push_back(r["strokes"].get<double>());
      f["lifts"].push_back(r["pen_lifts"].get<double>());
      f["t_total"].push_back(r["time_s"]["planned"].get<double>());
      for (const std::string k : {"drawing", "travel", "lifts"})
        f["t_" + k].push_back(r["time_s"]["planned_" + k].get<double>());
      f["runtime"].push_back(r["runtime_ms"]["total"].get<double>());
      // Lower bound: every pen-down millimetre at the speed cap, plus the ordering bound on the
      // pen-up moves under the overlapped move time (which no variant beats).
      OrderOptions bo;
      bo.mode = OrderMode::Greedy;
      OrderStats bs;
      const PenUpTimeCost overlapped(options.profile);
      order_strokes(o.plan.strokes, o.plan.home_mm, overlapped, bo, &bs);
      f["bound"].push_back(r["pen_down_mm"].get<double>() / options.profile.motion.draw_speed_mm_s.value + bs.bound);
      totals[mode].push_back(r["time_s"]["planned"].get<double>());
      if (o.limit_issues.empty() && o.safety.ok()) {
        const std::string gcode = o.gcode.empty() ? trajectory_to_gcode(o.trajectory, options.profile) : o.gcode;
        const nlohmann::json fw = firmware_estimate_report(gcode, o.trajectory, options.profile, &o.plan);
        if (fw.value("modelled", false) && fw.contains("lower_bound")) {
          f["arm"].push_back(fw["firmware_s"].get<double>());
          f["arm_bound"].push_back(fw["lower_bound"]["total_s"].get<double>());
          f["arm_ratio"].push_back(fw["lower_bound"]["ratio"].get<double>());
          f["arm_down"].push_back(fw["lower_bound"]["pen_down_s"].get<double>());
          f["arm_up"].push_back(fw["lower_bound"]["pen_up_s"].get<double>());
        }
      }
    }
    auto ratio_to = [&](const std::string& base) {
      if (totals[base].size() != totals[mode].size()) return std::string("");
      std::vector<double> q;
      for (std::size_t i = 0; i < totals[mode].size(); ++i) q.push_back(totals[mode][i] / totals[base][i]);
      return fmt(median(q), 3);
    };
    std::vector<double> over_bound;
    for (std::size_t i = 0; i < f["t_total"].size(); ++i) over_bound.push_back(f["t_total"][i] / f["bound"][i]);
    md << "| " << mode << " | " << sketches.size() << " | " << fmt(median(f["strokes"]), 0) << " | "
       << fmt(median(f["t_total"])) << " | " << fmt(median(f["t_drawing"])) << " | " << fmt(median(f["t_travel"]))
       << " | " << fmt(median(f["t_lifts"])) << " | " << fmt(median(f["bound"])) << " | " << fmt(median(over_bound), 3)
       << " | " << ratio_to("naive") << " | " << ratio_to("greedy") << " | " << fmt(median(f["runtime"]), 0) << " |\n";
    if (!f["arm"].empty()) {
      arm << "| " << mode << " | " << fmt(median(f["arm"])) << " | " << fmt(median(f["arm_bound"])) << " | "
          << fmt(median(f["arm_ratio"]), 3) << "× | " << fmt(median(f["arm_down"])) << " s | "
          << fmt(median(f["arm_up"])) << " s | " << fmt(median(f["runtime"]), 0) << " | "
          << fmt(*std::max_element(f["runtime"].begin(), f["runtime"].end()), 0) << " |\n";
      if (mode == "ours") ours_ratio = median(f["arm_ratio"]), ours_runtime = median(f["runtime"]);
    }
    std::cerr << mode << " done\n";
  }
  md << "\n" << arm.str();
  if (ours_ratio > 0) {
    md << "\n## Targets (issue 41)\n\n| target | measured | met |\n|---|---|---|\n"
       << "| ours on the arm ≤ 1.08× its lower bound (moonshot 1.05×), median per sketch | " << fmt(ours_ratio, 3)
       << "× | "
       << (ours_ratio <= 1.05   ? "yes, and the moonshot"
           : ours_ratio <= 1.08 ? "yes"
                                : "no")
       << " |\n"
       << "| planning ≤ 250 ms per sketch, median | " << fmt(ours_runtime, 0) << " ms | "
       << (ours_runtime <= 250 ? "yes" : "no") << " |\n";
  }
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << "# Plan benchmark (medians over the AiSketcher sketches)\n\n" << md.str();
  return 0;
}
