// Time-budget benchmark (`--time-budget S`, issue 20): what a budget keeps, on two corpora.
//  - The AiSketcher paper's own sketches (../shared/corpus/aisketcher, plain sketches: no parsing, so
//    length and position decide) at --paper-budget (60 s): how many fit, F of the kept strokes against
//    the sketch, planning time.
//  - Our portraits of the paper's photos (the `draw` pipeline, ranks from its face parsing) at each of
//    --budgets: how many fit or are refused with their shortest time, F of the kept strokes against the
//    full sketch, recall of the facial features' sketch pixels by the kept strokes (relative to the full
//    drawing's), planning time with the budget.
// Held out: the committed split's inputs (data/splits/aisketcher.json, --split), as everywhere. The rank
// weights and feature band were tuned when every fourth input in corpus order was held out; the report
// says how many of the split's held-out inputs that tuning saw (benchmarks/report_format.hpp).
// Times are seconds on the arm as the budget holds them (robot/seconds_on_board: firmware 4.10 with the
// board's CPU); medians.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/corpus/corpus_files.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "apps/pipeline/stroke_ranks.hpp"
#include "benchmarks/report_format.hpp"
#include "core/input_limits.hpp"
#include "io/image_file.hpp"
#include "planning/stroke_importance.hpp"
#include "vision/memory_reuse.hpp"

namespace fs = std::filesystem;
using namespace aisketch;
using nlohmann::json;

namespace {

struct Row {
  std::string name;
  bool held_out = false;
  bool fits = false, refused = false;
  double full_s = 0, on_arm_s = 0, shortest_s = 0;
  double f_kept = -1, feature_recall = -1;  // -1: not measured (refused, or no features)
  double f_full = -1;                       // the full drawing's F against the sketch
  double length_share = -1;                 // of the pen-down length, the share kept
  double f_ceiling = -1;                    // F if the whole budget drew at the pen's top speed (see speed_ceiling)
  double plan_ms = 0;
  int kept = 0, dropped = 0;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The sketch's ink on the parsed facial features (not the band around them), as a sketch of its own.
SketchRaster feature_pixels(const SketchRaster& frame, const cv::Mat& ranks_without_band) {
  SketchRaster f = frame;
  f.ink = frame.ink.clone();
  f.ink.setTo(0, ranks_without_band != uint8_t(StrokeRank::Feature));
  return f;
}

// One plan of `options` at `budget_s` (0: the full drawing), measured.
// One plan of `options` at `budget_s`, timed as a user's plan runs (no fidelity); then measured:
// F of the kept strokes against `on_paper`, and their recall of `features` (empty ink: not measured)
// over the full drawing's, `full_feature_recall`.
Row plan_row(PlanOptions options, double budget_s, const std::string& name, bool held, const SketchRaster& on_paper,
             const SketchRaster& features, double full_feature_recall) {
  Row row;
  row.name = name, row.held_out = held;
  options.time_budget_s = budget_s;
  options.measure_fidelity = false;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const PlanOutcome o = run_plan_pipeline(options);
    row.plan_ms = ms_since(t0);
    if (!o.budget) throw std::logic_error("no time_budget report");
    row.fits = o.budget->on_arm_s <= budget_s;
    row.full_s = o.budget->full_s, row.on_arm_s = o.budget->on_arm_s;
    row.kept = o.budget->strokes_kept, row.dropped = o.budget->strokes_dropped;
    const double length = o.budget->length_kept_mm + o.budget->length_dropped_mm;
    if (length > 0) row.length_share = o.budget->length_kept_mm / length;
    const double pen = options.profile.pen_width_mm;
    if (!on_paper.ink.empty()) row.f_kept = measure_fidelity(on_paper, o.plan.strokes, pen).f_score;
    if (!features.ink.empty() && full_feature_recall > 0)
      row.feature_recall = measure_fidelity(features, o.plan.strokes, pen).recall / full_feature_recall;
  } catch (const LimitError& e) {
    row.plan_ms = ms_since(t0);
    row.refused = true;
    const std::string m = e.what();
    const auto at = m.find("alone take ");
    if (at != std::string::npos) row.shortest_s = std::atof(m.c_str() + at + 11);
  }
  return row;
}

// The F a budget of `budget_s` could reach at best, if every second of it drew pen-down at the profile's
// top drawing speed (no lifts, no moves between strokes, no slowing at corners), each millimetre
// covering the sketch as the full drawing's average millimetre does: recall scales with the share of
// the full drawing's pen-down length that fits, precision stays the full drawing's.
double speed_ceiling(const Fidelity& full, double full_length_mm, double budget_s, double draw_speed_mm_s) {
  const double share = full_length_mm > 0 ? std::min(1.0, budget_s * draw_speed_mm_s / full_length_mm) : 1.0;
  const double r = full.recall * share, p = full.precision;
  return r + p > 0 ? 2 * r * p / (r + p) : 0.0;
}

std::vector<double> column(const std::vector<Row>& rows, bool held, double Row::*field, bool only_fitting) {
  std::vector<double> v;
  for (const Row& r : rows)
    if (r.held_out == held && (!only_fitting || !r.refused) && r.*field >= 0) v.push_back(r.*field);
  return v;
}

std::string share(const std::vector<Row>& rows, bool held, bool Row::*field) {
  int n = 0, k = 0;
  for (const Row& r : rows)
    if (r.held_out == held) ++n, k += (r.*field) ? 1 : 0;
  return std::to_string(k) + "/" + std::to_string(n);
}

json rows_json(const std::vector<Row>& rows) {
  json a = json::array();
  for (const Row& r : rows)
    a.push_back({{"name", r.name},
                 {"held_out", r.held_out},
                 {"fits", r.fits},
                 {"refused", r.refused},
                 {"full_s", r.full_s},
                 {"on_arm_s", r.on_arm_s},
                 {"shortest_s", r.shortest_s},
                 {"f_kept", r.f_kept},
                 {"feature_recall", r.feature_recall},
                 {"f_full", r.f_full},
                 {"f_ceiling", r.f_ceiling},
                 {"length_share", r.length_share},
                 {"plan_ms", r.plan_ms},
                 {"kept", r.kept},
                 {"dropped", r.dropped}});
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Time-budget benchmark: the paper's sketches at one budget, our portraits of its photos at several"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out;
  std::vector<double> budgets = {30, 45, 60, 90};
  double paper_budget = 60;
  int limit = 0;
  bool json_out = false;
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--budgets", budgets, "Budgets for our portraits, seconds on the arm")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--paper-budget", paper_budget, "Budget for the paper's sketches (0: skip them)")
      ->capture_default_str();
  app.add_option("--limit", limit, "At most this many inputs of each corpus (0: all)")->capture_default_str();
  app.add_option("--out", out, "Write time_budget.md and time_budget.json into this folder");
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
  const PlanFlags flags;
  json result = {{"budgets", budgets}, {"paper_budget", paper_budget}, {"split", split_path}};
  std::vector<std::string> tuning_notes;
  std::ostringstream md;
  md << "# Time-budget benchmark\n\n"
        "`--time-budget S` keeps the most important strokes that fit S seconds on the arm (firmware 4.10 with the "
        "board's CPU). "
        "Held out: the inputs of the committed split (data/splits/aisketcher.json), which training drops too. "
        "Medians; F of the kept strokes against the sketch they came from (`strokes`' fidelity).\n\n";

  // The paper's sketches.
  std::vector<Row> paper;
  if (paper_budget > 0) {
    std::vector<fs::path> sketches = aisketcher_sketches(shared);
    if (limit > 0 && int(sketches.size()) > limit) sketches.resize(std::size_t(limit));
    for (std::size_t i = 0; i < sketches.size(); ++i) {
      std::cerr << "\rpaper sketches " << i + 1 << "/" << sketches.size() << std::flush;
      const PlanOptions options = plan_options_from(flags, sketches[i].string());
      const SketchRaster on_paper = extract_sketch_strokes(options).on_paper;
      paper.push_back(plan_row(options, paper_budget, sketches[i].filename().string(), split.held_out(sketches[i]),
                               on_paper, SketchRaster{}, -1));
    }
    std::cerr << "\n";
    result["paper"] = rows_json(paper);
    const EarlierTuning t = earlier_tuning(sketches, split);
    result["paper_earlier_tuning"] = {{"held_out", t.held_out}, {"seen_before", t.seen_before}};
    tuning_notes.push_back("The paper's sketches: " + earlier_tuning_note(t, "the rank weights"));
    md << "## The paper's sketches at " << fmt(paper_budget, 0) << " s (no parsing: length and position decide)\n\n"
       << "| split | fit | refused | full s | on the arm s | F kept | plan ms |\n|---|---|---|---|---|---|---|\n";
    for (const bool held : {false, true}) {
      md << "| " << (held ? "held out" : "tuning") << " | " << share(paper, held, &Row::fits) << " | "
         << share(paper, held, &Row::refused) << " | " << fmt(median(column(paper, held, &Row::full_s, true))) << " | "
         << fmt(median(column(paper, held, &Row::on_arm_s, true))) << " | "
         << fmt(median(column(paper, held, &Row::f_kept, true)), 3) << " | "
         << fmt(median(column(paper, held, &Row::plan_ms, false)), 0) << " |\n";
    }
    md << "\n";
  }

  // Our portraits of the paper's photos.
  std::vector<fs::path> photos = corpus_photos(shared, "aisketcher");
  if (limit > 0 && int(photos.size()) > limit) photos.resize(std::size_t(limit));
  std::map<double, std::vector<Row>> ours;
  std::vector<double> full_plan_ms;  // the same portraits planned in full, for comparison
  double draw_speed = 0;             // the profile's, mm/s
  if (!photos.empty()) {
    const auto pipeline = make_portrait_pipeline(PortraitFlags{});
    for (std::size_t i = 0; i < photos.size(); ++i) {
      std::cerr << "\rportraits " << i + 1 << "/" << photos.size() << std::flush;
      const PortraitResult r = pipeline->run(read_photo(photos[i].string()));
      PlanOptions options = plan_options_from(flags, photos[i].string());
      options.raster = r.candidates.front().sketch;
      options.stroke_ranks = stroke_ranks_from_parsing(r.classes, options.raster.size());
      // The sketch and its feature pixels on the paper, the full drawing (timed) and its own recall of
      // the features: the reference for the kept drawing's.
      const SketchRaster on_paper = extract_sketch_strokes(options).on_paper;
      SketchRaster features;
      double full_recall = -1;
      const auto t0 = std::chrono::steady_clock::now();
      const PlanOutcome full = run_plan_pipeline(options);
      full_plan_ms.push_back(ms_since(t0));
      if (!r.classes.empty()) {
        features =
            feature_pixels(on_paper, stroke_ranks_from_parsing(r.classes, on_paper.ink.size(), kOutlineBandPx, 0));
        if (cv::countNonZero(features.ink) > 0)
          full_recall = measure_fidelity(features, full.plan.strokes, options.profile.pen_width_mm).recall;
        else
          features = SketchRaster{};
      }
      draw_speed = options.profile.motion.draw_speed_mm_s.value;
      const Fidelity full_fidelity = measure_fidelity(on_paper, full.plan.strokes, options.profile.pen_width_mm);
      double full_length = 0;
      for (const Stroke& s : full.plan.strokes) full_length += s.length();
      for (const double b : budgets) {
        Row row = plan_row(options, b, photos[i].filename().string(), split.held_out(photos[i]), on_paper, features,
                           full_recall);
        row.f_full = full_fidelity.f_score;
        row.f_ceiling = speed_ceiling(full_fidelity, full_length, b, options.profile.motion.draw_speed_mm_s.value);
        ours[b].push_back(row);
      }
    }
    std::cerr << "\n";
    json o = json::object();
    for (const auto& [b, rows] : ours) o[fmt(b, 0)] = rows_json(rows);
    result["portraits"] = o;
    result["full_plan_ms"] = full_plan_ms;
    const EarlierTuning t = earlier_tuning(photos, split);
    result["portraits_earlier_tuning"] = {{"held_out", t.held_out}, {"seen_before", t.seen_before}};
    tuning_notes.push_back("Our portraits: " + earlier_tuning_note(t, "the rank weights and the feature band"));
    md << "## Our portraits of the paper's photos (ranks from the face parsing)\n\n"
       << "| budget s | split | fit | refused | full s | on the arm s | length kept | F kept | F full | F ceiling | "
          "feature recall | plan ms |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [b, rows] : ours)
      for (const bool held : {false, true}) {
        md << "| " << fmt(b, 0) << " | " << (held ? "held out" : "tuning") << " | " << share(rows, held, &Row::fits)
           << " | " << share(rows, held, &Row::refused) << " | " << fmt(median(column(rows, held, &Row::full_s, true)))
           << " | " << fmt(median(column(rows, held, &Row::on_arm_s, true))) << " | "
           << fmt(median(column(rows, held, &Row::length_share, true)), 2) << " | "
           << fmt(median(column(rows, held, &Row::f_kept, true)), 3) << " | "
           << fmt(median(column(rows, held, &Row::f_full, true)), 3) << " | "
           << fmt(median(column(rows, held, &Row::f_ceiling, true)), 3) << " | "
           << fmt(median(column(rows, held, &Row::feature_recall, true)), 3) << " | "
           << fmt(median(column(rows, held, &Row::plan_ms, false)), 0) << " |\n";
      }
    md << "\nThe same portraits planned in full: " << fmt(median(full_plan_ms), 0) << " ms median.\n"
       << "\nFeature recall: the share of the sketch's ink on the parsed brows, eyes, nose, lips and mouth that the "
          "kept strokes "
          "cover, over the share the full drawing covers. Length kept: the kept strokes' share of the full drawing's "
          "pen-down length. F full: the whole drawing's F against the sketch (what the clean-up "
          "leaves). F ceiling: the best a budget could reach if all of it drew pen-down at the profile's top drawing "
          "speed ("
       << fmt(draw_speed, 0)
       << " mm/s; no lifts, no moves between strokes, no corners), each millimetre covering the sketch as well as the "
          "full "
          "drawing's average one: recall scaled by the share of the full pen-down length that fits, the full drawing's "
          "precision.\n\n";
  }

  if (!tuning_notes.empty()) {
    md << "## How unseen the held-out inputs are\n\n";
    for (const std::string& n : tuning_notes) md << "- " << n << ".\n";
    md << "\n";
  }
  // The targets, on the held-out inputs.
  md << "## Targets (held-out inputs)\n\n";
  auto every_fits_or_refused = [](const std::vector<Row>& rows) {
    int bad = 0;
    for (const Row& r : rows)
      if (r.held_out && !r.fits && !r.refused) ++bad;
    return bad;
  };
  if (ours.count(45)) {
    const auto& rows = ours[45];
    md << "- `--time-budget 45` on our portraits: " << share(rows, true, &Row::fits) << " fit, "
       << share(rows, true, &Row::refused) << " refused with their shortest time, " << every_fits_or_refused(rows)
       << " neither (target 0)\n"
       << target_line("  F against the full sketch, median", median(column(rows, true, &Row::f_kept, true)), 0.85, true,
                      3)
       << " (the kept strokes are " << fmt(100 * median(column(rows, true, &Row::length_share, true)), 0)
       << "% of the pen-down length; the speed ceiling " << fmt(median(column(rows, true, &Row::f_ceiling, true)), 3)
       << ", the full drawing's F " << fmt(median(column(rows, true, &Row::f_full, true)), 3) << ")\n"
       << target_line("  facial features' recall, median", median(column(rows, true, &Row::feature_recall, true)), 0.98,
                      true, 3)
       << "\n"
       << target_line("  planning with the budget, median ms", median(column(rows, true, &Row::plan_ms, false)), 400,
                      false, 0)
       << "\n";
  }
  if (!paper.empty() && paper_budget == 60) {
    int fit = 0, n = 0;
    for (const Row& r : paper)
      if (r.held_out) ++n, fit += r.fits ? 1 : 0;
    md << "- `--time-budget 60` on the paper's sketches: " << fit << "/" << n << " fit (target: every one)\n"
       << target_line("  F, median", median(column(paper, true, &Row::f_kept, true)), 0.92, true, 3) << "\n";
  }
  if (json_out)
    std::cout << result.dump(2) << std::endl;
  else
    std::cout << md.str();
  if (!out.empty()) {
    fs::create_directories(out);
    std::ofstream(fs::path(out) / "time_budget.md") << md.str();
    std::ofstream(fs::path(out) / "time_budget.json") << result.dump(1) << "\n";
  }
  return 0;
}
