#include "apps/strokes_command.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/command_guard.hpp"
#include "apps/data_paths.hpp"
#include "apps/exit_codes.hpp"
#include "apps/output_dir.hpp"
#include "kinematics/json_fields.hpp"
#include "kinematics/workcell.hpp"
#include "planning/fidelity.hpp"
#include "core/input_error.hpp"
#include "planning/raster_input.hpp"
#include "planning/svg_writer.hpp"
#include "apps/plan_flags.hpp"
#include "planning/stroke_extractor.hpp"

namespace aisketch {

namespace {

struct StrokesArgs {
  std::string input, outdir, robot = "uarm_swift_pro_v4", extractor = extractor_methods().front().name;
  double threshold = 0.5, brush_mm = -1, detail_mm = -1;
  double join_reach_brushes = StrokeExtractorOptions{}.join_reach_brushes, join_off_ink_px = StrokeExtractorOptions{}.join_off_ink_px;
  int speckle_px = 3;
  bool json = false;
};

int run_strokes(const StrokesArgs& a) {
  const RobotProfile profile = load_robot_profile(resolve_robot_profile(a.robot));
  check_extractor_flag(a.extractor);
  OutputDir out(a.outdir);
  const Workcell cell(profile);
  const SketchRaster sketch = fit_to_paper(binarize(read_gray_image(a.input, {50.0, a.threshold}), a.threshold), cell.paper_width_mm(), cell.paper_height_mm());
  const double brush = a.brush_mm > 0 ? a.brush_mm : profile.pen_width_mm;
  StrokeExtractorOptions options;
  options.method = a.extractor;
  options.brush_mm = brush;
  options.speckle_px = a.speckle_px;
  options.paper_floor = true;
  options.join_reach_brushes = a.join_reach_brushes;
  options.join_off_ink_px = a.join_off_ink_px;
  if (a.detail_mm >= 0) options.tracer.simplify_px = a.detail_mm / sketch.mm_per_px;
  ExtractionStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Stroke> strokes = extract_strokes(sketch, options, &stats);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const Fidelity f = measure_fidelity(sketch, strokes, brush);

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
  const nlohmann::json report = {{"input", a.input},
                                 {"extractor", a.extractor},
                                 {"strokes", strokes.size()},
                                 {"line_strokes", stats.line_strokes},
                                 {"fill_strokes", stats.fill_strokes},
                                 {"marks", stats.marks.marks},
                                 {"specks_removed", stats.specks_removed},
                                 {"trail_floor", stats.trail_floor},
                                 {"joins", {{"added", stats.joins.joins}, {"candidates", stats.joins.candidates}, {"length_mm", stats.joins.joined_mm}}},
                                 {"pen_down_mm", length},
                                 {"brush_mm", brush},
                                 {"fidelity", {{"recall", f.recall}, {"precision", f.precision}, {"f_score", f.f_score}, {"tolerance_px", 1}}},
                                 {"extraction_ms", ms}};
  out.write("strokes.json", nlohmann::json{{"format", "aisketch-strokes"}, {"version", 1}, {"report", report}, {"strokes", list}}.dump() + "\n");
  std::vector<uchar> png;
  cv::imencode(".png", f.overlay, png);
  out.write("overlay.png", std::string(png.begin(), png.end()));
  out.commit();
  if (a.json) std::cout << report.dump(2) << std::endl;
  else
    std::cout << strokes.size() << " strokes, " << length << " mm pen-down; fidelity F " << f.f_score << " (recall " << f.recall << ", precision "
              << f.precision << ") -> " << a.outdir << "/ (strokes.svg, strokes.json, overlay.png)" << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_strokes_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<StrokesArgs>();
  CLI::App* cmd = app.add_subcommand("strokes", "Extract strokes from a raster sketch, with a fidelity overlay");
  cmd->add_option("SKETCH", args->input, "Raster line drawing")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder")->required();
  cmd->add_option("--extractor", args->extractor, kExtractorHelp)->capture_default_str();
  cmd->add_option("--threshold", args->threshold, "Ink where gray < threshold")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--brush", args->brush_mm, "Brush width in mm for the fidelity render (default: the profile's pen width)");
  cmd->add_option("--robot", args->robot, "Robot profile (paper size, pen width)")->capture_default_str();
  cmd->add_option("--detail", args->detail_mm, "Simplification tolerance in paper mm (default: 0.5 sketch px)");
  cmd->add_option("--join-reach", args->join_reach_brushes, kJoinReachHelp)->check(CLI::Range(0.0, 20.0))->capture_default_str();
  cmd->add_option("--join-off-ink", args->join_off_ink_px, kJoinOffInkHelp)->check(CLI::Range(0.0, 100.0))->capture_default_str();
  cmd->add_option("--speckle", args->speckle_px, "Ink components below this many pixels are dropped")->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_strokes(*args); }); });
}

}  // namespace aisketch
