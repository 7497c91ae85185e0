// Stroke clean-up benchmark (issue 20, part 1): what double-line merging and gap bridging
// (planning/stroke_cleanup.hpp) do to the drawing time and to the fidelity, on two corpora:
//  - our portraits of the AiSketcher paper's photos (../shared/corpus/aisketcher, the `draw` pipeline);
//  - the paper's own sketches.
// Each input is planned once per clean-up mode (none, merge, bridge, all) with the same order search
// (a fixed kick count, so the runs repeat exactly); per input, the time on the arm (firmware 4.10 with
// the board's CPU, robot/seconds_on_board) over the uncleaned plan's, and F of the drawn strokes
// against the sketch (`strokes`' fidelity). Held out: the committed split's inputs
// (data/splits/aisketcher.json, --split), as everywhere; the clean-up's reaches were tuned when every
// fourth input in corpus order was held out, and the report says how many of the split's held-out
// inputs that tuning saw. Medians. With --cache DIR the portraits'
// sketches are kept there (PNG) and read back by later runs, so tuning runs skip the synthesis.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/corpus/corpus_files.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "apps/pipeline/stroke_ranks.hpp"
#include "benchmarks/report_format.hpp"
#include "io/image_file.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "vision/memory_reuse.hpp"

namespace fs = std::filesystem;
using namespace aisketch;
using nlohmann::json;

namespace {

struct Run {
  double on_arm_s = 0, f = 0, pen_down_mm = 0, cleanup_ms = 0;
  int strokes = 0, merges = 0, bridges = 0;
};

struct Input {
  std::string name;
  bool held_out = false;
  std::map<CleanupMode, Run> runs;
};

Run plan_once(PlanOptions options, CleanupMode mode) {
  options.cleanup.mode = mode;
  options.measure_fidelity = true;
  const PlanOutcome o = run_plan_pipeline(options);
  Run r;
  r.on_arm_s = seconds_on_board(trajectory_to_gcode(o.trajectory, options.profile), options.profile)
                   .value_or(o.trajectory.duration());
  r.f = o.fidelity ? o.fidelity->f_score : 0.0;
  r.strokes = int(o.plan.strokes.size());
  for (const Stroke& s : o.plan.strokes) r.pen_down_mm += s.length();
  r.merges = o.cleanup.merge.merges;
  r.bridges = o.cleanup.bridge.bridges;
  for (const auto& [stage, ms] : o.runtime_ms)
    if (stage == "cleanup") r.cleanup_ms = ms;
  return r;
}

std::vector<double> values(const std::vector<Input>& inputs, bool held, CleanupMode mode, double Run::*field,
                           bool relative) {
  std::vector<double> v;
  for (const Input& in : inputs) {
    if (in.held_out != held) continue;
    const Run& r = in.runs.at(mode);
    const double base = in.runs.at(CleanupMode::None).*field;
    if (relative) {
      if (base > 0) v.push_back(r.*field / base);
    } else {
      v.push_back(r.*field);
    }
  }
  return v;
}

std::vector<double> counts(const std::vector<Input>& inputs, bool held, CleanupMode mode, int Run::*field,
                           bool relative) {
  std::vector<double> v;
  for (const Input& in : inputs) {
    if (in.held_out != held) continue;
    const double base = in.runs.at(CleanupMode::None).*field, x = in.runs.at(mode).*field;
    if (!relative)
      v.push_back(x);
    else if (base > 0)
      v.push_back(x / base);
  }
  return v;
}

void table(std::ostringstream& md, const std::vector<Input>& inputs, const std::vector<CleanupMode>& modes) {
  md << "| clean-up | split | inputs | on the arm s | × none | F | strokes | × none | pen-down × none | merges | "
        "bridges | clean-up ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CleanupMode m : modes)
    for (const bool held : {false, true}) {
      const auto n = values(inputs, held, m, &Run::on_arm_s, false).size();
      if (n == 0) continue;
      md << "| " << to_string(m) << " | " << (held ? "held out" : "tuning") << " | " << n << " | "
         << fmt(median(values(inputs, held, m, &Run::on_arm_s, false))) << " | "
         << fmt(median(values(inputs, held, m, &Run::on_arm_s, true)), 3) << " | "
         << fmt(median(values(inputs, held, m, &Run::f, false)), 3) << " | "
         << fmt(median(counts(inputs, held, m, &Run::strokes, false)), 0) << " | "
         << fmt(median(counts(inputs, held, m, &Run::strokes, true)), 3) << " | "
         << fmt(median(values(inputs, held, m, &Run::pen_down_mm, true)), 3) << " | "
         << fmt(median(counts(inputs, held, m, &Run::merges, false)), 0) << " | "
         << fmt(median(counts(inputs, held, m, &Run::bridges, false)), 0) << " | "
         << fmt(median(values(inputs, held, m, &Run::cleanup_ms, false)), 1) << " |\n";
    }
  md << "\n";
}

json inputs_json(const std::vector<Input>& inputs) {
  json a = json::array();
  for (const Input& in : inputs) {
    json runs = json::object();
    for (const auto& [m, r] : in.runs)
      runs[to_string(m)] = {{"on_arm_s", r.on_arm_s},       {"f", r.f},           {"strokes", r.strokes},
                            {"pen_down_mm", r.pen_down_mm}, {"merges", r.merges}, {"bridges", r.bridges},
                            {"cleanup_ms", r.cleanup_ms}};
    a.push_back({{"name", in.name}, {"held_out", in.held_out}, {"runs", runs}});
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stroke clean-up benchmark: drawing time and F with and without double-line merging and gap bridging"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out, cache;
  int limit = 0;
  long kicks = 60;
  bool json_out = false, skip_paper = false;
  std::vector<std::string> settings, mode_names = {"merge", "bridge", "fit", "auto"};
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--limit", limit, "At most this many inputs of each corpus (0: all)")->capture_default_str();
  app.add_option("--kicks", kicks, "Order search kicks per plan (fixed, so that runs repeat)")->capture_default_str();
  app.add_option("--cache", cache, "Keep our portraits' sketches in this folder and reuse them");
  app.add_option("--set", settings, "key=value planner settings, as `bench --set`");
  app.add_flag("--no-paper", skip_paper, "Only our portraits");
  app.add_option("--modes", mode_names, "Clean-up modes to compare (none is always run: the ratios are against it)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--out", out, "Write cleanup.md and cleanup.json into this folder");
  std::string split_path = std::string(AISKETCH_BENCH_DATA_DIR) + "/splits/aisketcher.json";
  app.add_option("--split", split_path, "The held-out split")->capture_default_str();
  app.add_flag("--json", json_out, "Print the JSON instead of the Markdown");
  CLI11_PARSE(app, argc, argv);
  reuse_freed_memory();

  HeldOutSplit split;
  try {
    split = HeldOutSplit::load(split_path);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  PlanFlags flags;
  flags.max_kicks = kicks;
  flags.order_time_ms = 600000;
  try {
    for (const std::string& s : settings) apply_setting(flags, s);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  std::vector<CleanupMode> modes = {CleanupMode::None};
  try {
    for (const std::string& m : mode_names)
      if (parse_cleanup_mode(m) != CleanupMode::None) modes.push_back(parse_cleanup_mode(m));
  } catch (const std::exception& e) {
    std::cerr << "error: --modes: " << e.what() << std::endl;
    return 2;
  }
  auto plan_all = [&](const PlanOptions& options, const std::string& name, bool held) {
    Input in{name, held, {}};
    for (const CleanupMode m : modes) in.runs[m] = plan_once(options, m);
    return in;
  };

  std::vector<std::string> tuning_notes;
  json earlier = json::object();
  // Our portraits of the paper's photos.
  std::vector<fs::path> photos = corpus_photos(shared, "aisketcher");
  if (limit > 0 && int(photos.size()) > limit) photos.resize(std::size_t(limit));
  if (!photos.empty()) {
    const EarlierTuning t = earlier_tuning(photos, split);
    earlier["portraits"] = {{"held_out", t.held_out}, {"seen_before", t.seen_before}};
    tuning_notes.push_back("Our portraits: " + earlier_tuning_note(t, "the reaches"));
  }
  std::vector<Input> ours;
  if (!photos.empty()) {
    std::unique_ptr<PortraitPipeline> pipeline;
    if (!cache.empty()) fs::create_directories(cache);
    for (std::size_t i = 0; i < photos.size(); ++i) {
      std::cerr << "\rportraits " << i + 1 << "/" << photos.size() << std::flush;
      const std::string stem = photos[i].parent_path().filename().string() + "_" + photos[i].stem().string();
      const fs::path cached = cache.empty() ? fs::path() : fs::path(cache) / (stem + ".png");
      const fs::path cached_ranks = cache.empty() ? fs::path() : fs::path(cache) / (stem + ".ranks.png");
      cv::Mat sketch, ranks;
      if (!cached.empty() && fs::exists(cached) && fs::exists(cached_ranks)) {
        sketch = cv::imread(cached.string(), cv::IMREAD_GRAYSCALE);
        ranks = cv::imread(cached_ranks.string(), cv::IMREAD_GRAYSCALE);
      }
      if (sketch.empty() || ranks.empty()) {
        if (!pipeline) pipeline = make_portrait_pipeline(PortraitFlags{});
        const PortraitResult r = pipeline->run(read_photo(photos[i].string()));
        sketch = r.candidates.front().sketch;
        ranks = stroke_ranks_from_parsing(r.classes, sketch.size());
        if (ranks.empty())
          ranks = cv::Mat::zeros(sketch.size(), CV_8UC1);  // no parsing (the universal path): every pixel Unknown
        if (!cached.empty()) cv::imwrite(cached.string(), sketch), cv::imwrite(cached_ranks.string(), ranks);
      }
      PlanOptions options = plan_options_from(flags, photos[i].string());
      options.raster = sketch;
      options.stroke_ranks = ranks;  // as `draw` gives them: the facial features' lines are not merged
      ours.push_back(plan_all(options, stem, split.held_out(photos[i])));
    }
    std::cerr << "\n";
  }
  // The paper's sketches.
  std::vector<Input> paper;
  if (!skip_paper) {
    std::vector<fs::path> sketches = aisketcher_sketches(shared);
    if (limit > 0 && int(sketches.size()) > limit) sketches.resize(std::size_t(limit));
    const EarlierTuning t = earlier_tuning(sketches, split);
    earlier["paper"] = {{"held_out", t.held_out}, {"seen_before", t.seen_before}};
    tuning_notes.push_back("The paper's sketches: " + earlier_tuning_note(t, "the reaches"));
    for (std::size_t i = 0; i < sketches.size(); ++i) {
      std::cerr << "\rpaper sketches " << i + 1 << "/" << sketches.size() << std::flush;
      paper.push_back(plan_all(plan_options_from(flags, sketches[i].string()), sketches[i].filename().string(),
                               split.held_out(sketches[i])));
    }
    std::cerr << "\n";
  }

  std::ostringstream md;
  md << "# Stroke clean-up benchmark\n\n"
        "Each input planned once per `--cleanup` mode with the same order search ("
     << kicks
     << " kicks). On the arm: firmware 4.10 with the "
        "board's CPU (the time the report gives). × none: per input, over the same input planned without clean-up; "
        "medians. F: the drawn "
        "strokes against the sketch (`strokes`' fidelity). Held out: the inputs of the committed split "
        "(data/splits/aisketcher.json), which training drops too.\n\n";
  if (!ours.empty()) {
    md << "## Our portraits of the paper's photos\n\n";
    table(md, ours, modes);
  }
  if (!paper.empty()) {
    md << "## The paper's sketches\n\n";
    table(md, paper, modes);
  }
  if (!tuning_notes.empty()) {
    md << "## How unseen the held-out inputs are\n\n";
    for (const std::string& n : tuning_notes) md << "- " << n << ".\n";
    md << "\n";
  }
  if (!ours.empty() && ours.front().runs.count(kDefaultCleanup)) {
    const double f_none = median(values(ours, true, CleanupMode::None, &Run::f, false));
    md << "## Targets (our portraits, held out, the default `" << to_string(kDefaultCleanup) << "` against `none`)\n\n"
       << target_line("drawing time on the arm, × none",
                      median(values(ours, true, kDefaultCleanup, &Run::on_arm_s, true)), 0.85, false, 3)
       << "\n"
       << target_line("F against the sketch", median(values(ours, true, kDefaultCleanup, &Run::f, false)), 0.95, true,
                      3)
       << "\n"
       << "- F against the sketch without clean-up, for comparison: " << fmt(f_none, 3)
       << (f_none < 0.95 ? " — itself under 0.95: the strokes as extracted already miss that much of the sketch (a 1.2 "
                           "mm pen over the "
                           "network's thin, close lines), so no clean-up can reach the target; the clean-up's own cost "
                           "is the difference"
                         : "")
       << "\n";
  }
  json result = {{"kicks", kicks},
                 {"split", split_path},
                 {"earlier_tuning", earlier},
                 {"portraits", inputs_json(ours)},
                 {"paper", inputs_json(paper)}};
  if (json_out)
    std::cout << result.dump(2) << std::endl;
  else
    std::cout << md.str();
  if (!out.empty()) {
    fs::create_directories(out);
    std::ofstream(fs::path(out) / "cleanup.md") << md.str();
    std::ofstream(fs::path(out) / "cleanup.json") << result.dump(1) << "\n";
  }
  return 0;
}
