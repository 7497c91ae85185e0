#include "apps/commands/strokes_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "io/json_fields.hpp"
#include "io/png_codec.hpp"
#include "kinematics/workcell.hpp"
#include "planning/fidelity.hpp"
#include "core/input_error.hpp"
#include "planning/raster_input.hpp"
#include "io/svg_writer.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_settings.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/plan_report.hpp"
#include "planning/stroke_extractor.hpp"

namespace aisketch {

namespace {

struct StrokesArgs {
  std::string input, outdir, robot = kDefaultRobot, extractor = to_string(kDefaultExtractor),
                             cleanup = to_string(kDefaultCleanup);
  double threshold = PlanOptions{}.threshold, pen_width_mm = -1, detail_mm = -1;
  double join_reach_brushes = StrokeExtractorOptions{}.join_reach_brushes,
         join_off_ink_px = StrokeExtractorOptions{}.join_off_ink_px;
  int speckle_px = StrokeExtractorOptions{}.speckle_px;
  bool json = false;
};

int run_strokes(const StrokesArgs& a) {
  PlanOptions plan;
  plan.input = a.input;
  plan.profile = load_robot_profile(resolve_robot_profile(a.robot));
  plan.extraction.method = parse_plan_mode<ExtractorMethod>(a.extractor);
  plan.cleanup.mode = parse_plan_mode<CleanupMode>(a.cleanup);
  if (looks_like_svg(a.input))
    throw InputError("'" + a.input +
                     "': strokes reads raster sketches; an SVG's paths are its strokes (plan or order it)");
  OutputDir out(a.outdir);
  const Workcell cell(plan.profile);
  // The brush is the pen: the extraction and the fidelity render both use it, as `plan` does.
  if (a.pen_width_mm > 0) plan.profile.pen_width_mm = a.pen_width_mm;
  const double brush = plan.profile.pen_width_mm;
  plan.threshold = a.threshold;
  plan.simplify_mm = a.detail_mm;
  plan.extraction.speckle_px = a.speckle_px;
  plan.extraction.paper_floor = true;
  plan.extraction.join_reach_brushes = a.join_reach_brushes;
  plan.extraction.join_off_ink_px = a.join_off_ink_px;
  const SketchStrokes extracted = extract_sketch_strokes(plan);
  const std::vector<Stroke>& strokes = extracted.strokes;
  const ExtractionStats& stats = extracted.extraction;
  double ms = 0;
  for (const auto& [stage, stage_ms] : extracted.runtime_ms)
    if (stage == "extract") ms = stage_ms;
  const Fidelity f = measure_fidelity(extracted.on_paper, strokes, brush);

  Plan as_extracted;
  as_extracted.strokes = strokes;
  for (std::size_t i = 0; i < strokes.size(); ++i) as_extracted.steps.push_back({i, false, 0});
  out.write("strokes.svg", plan_to_svg(as_extracted, cell.paper_width_mm(), cell.paper_height_mm(), brush));
  nlohmann::json list = nlohmann::json::array();
  double length = 0;
  for (const Stroke& s : strokes) {
    nlohmann::json pts = nlohmann::json::array();
    for (const Vec2& p : s.points) pts.push_back({std::round(p.x() * 1000) / 1000, std::round(p.y() * 1000) / 1000});
    list.push_back({{"closed", s.closed}, {"kind", s.kind == StrokeKind::Fill ? "fill" : "line"}, {"points_mm", pts}});
    length += s.length();
  }
  const nlohmann::json report = {
      {"input", a.input},
      {"extractor", a.extractor},
      {"short_strokes_dropped", extracted.short_strokes_dropped},
      {"strokes", strokes.size()},
      {"line_strokes", stats.line_strokes},
      {"fill_strokes", stats.fill_strokes},
      {"marks", stats.marks.marks},
      {"specks_removed", stats.specks_removed},
      {"trail_floor", stats.trail_floor},
      {"joins",
       {{"added", stats.joins.joins}, {"candidates", stats.joins.candidates}, {"length_mm", stats.joins.joined_mm}}},
      {"cleanup", cleanup_report(plan.cleanup.mode, extracted.cleanup)},
      {"pen_down_mm", length},
      {"pen_width_mm", brush},
      {"fidelity", {{"recall", f.recall}, {"precision", f.precision}, {"f_score", f.f_score}, {"tolerance_px", 1}}},
      {"extraction_ms", ms},
      {"warnings", extracted.warnings}};
  out.write(
      "strokes.json",
      nlohmann::json{{"format", "aisketch-strokes"}, {"version", 1}, {"report", report}, {"strokes", list}}.dump() +
          "\n");
  out.write("overlay.png", encode_png(f.overlay));
  out.commit();
  if (a.json)
    std::cout << report.dump(2) << std::endl;
  else
    std::cout << strokes.size() << " strokes, " << length << " mm pen-down; fidelity F " << f.f_score << " (recall "
              << f.recall << ", precision " << f.precision << ") -> " << a.outdir
              << "/ (strokes.svg, strokes.json, overlay.png)" << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_strokes_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<StrokesArgs>();
  CLI::App* cmd = app.add_subcommand("strokes", "Extract strokes from a raster sketch, with a fidelity overlay");
  cmd->add_option("SKETCH", args->input, "Raster line drawing")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder")->required();
  cmd->add_option("--extractor", args->extractor, kExtractorHelp)->capture_default_str();
  cmd->add_option("--cleanup", args->cleanup, kCleanupHelp)->capture_default_str();
  cmd->add_option("--threshold", args->threshold, "Ink where gray < threshold")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option(
      "--pen-width,--brush", args->pen_width_mm,
      "Pen width in mm for the fidelity render (default: the profile's pen width; --brush is its older name)");
  cmd->add_option("--robot", args->robot, "Robot profile (paper size, pen width)")->capture_default_str();
  cmd->add_option("--detail", args->detail_mm, "Simplification tolerance in paper mm (default: 0.5 sketch px)");
  cmd->add_option("--join-reach", args->join_reach_brushes, kJoinReachHelp)
      ->check(CLI::Range(0.0, 20.0))
      ->capture_default_str();
  cmd->add_option("--join-off-ink", args->join_off_ink_px, kJoinOffInkHelp)
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--speckle", args->speckle_px, "Ink components below this many pixels are dropped")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_strokes(*args); }); });
}

}  // namespace aisketch
