#include "apps/commands/draw_command.hpp"

#include <chrono>
#include <future>
#include <iostream>
#include <memory>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "apps/pipeline/overview_figure.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_outputs.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "apps/pipeline/stroke_ranks.hpp"
#include "apps/commands/stage_progress_printer.hpp"
#include "apps/commands/stop_signal.hpp"
#include "core/input_error.hpp"
#include "vision/memory_reuse.hpp"

namespace aisketch {

namespace {

struct DrawArgs {
  std::string input, outdir;
  PortraitFlags portrait;
  PlanFlags plan;
  int pick = 1;
  bool json = false, quiet = false;
};

int run_draw(const DrawArgs& a) {
  reuse_freed_memory();  // one photo per process: keep libtorch's freed activations for reuse
  install_interrupt_handlers();
  const auto t0 = std::chrono::steady_clock::now();
  if (a.pick > a.portrait.alternatives) {
    throw InputError("--pick " + std::to_string(a.pick) + " is beyond --alternatives " +
                     std::to_string(a.portrait.alternatives));
  }
  PlanOptions options = plan_options_from(a.plan, a.input);
  // Models, sketch, the plan of the sketch's raster, the write.
  std::vector<std::string> declared{"load models and photo", "sketch (detect, align, parse, synthesize)"};
  for (std::string& s : plan_stages(SketchFormat::Raster, options)) declared.push_back(std::move(s));
  declared.emplace_back("write");
  StageProgressPrinter stages(declared, a.quiet);
  stages.begin("load models and photo");
  const cv::Mat photo = read_photo(a.input);  // a bad photo is refused before the models load
  // Never destroyed: the process ends right after this command, and tearing the models down was a
  // measurable part of every cold draw.
  const PortraitPipeline* pipeline = make_portrait_pipeline(a.portrait).release();
  OutputDir out(a.outdir);
  stages.begin("sketch (detect, align, parse, synthesize)");
  const PortraitResult r = pipeline->run(photo);
  options.raster = r.candidates[std::size_t(a.pick - 1)].sketch;
  options.stroke_ranks = stroke_ranks_from_parsing(r.classes, options.raster.size());  // what --time-budget keeps
  // The portrait's PNGs are encoded on the other core while the plan is made.
  auto encoded = std::async(std::launch::async, [&r] { return portrait_files(r); });

  PlanOutcome o = run_plan_pipeline(
      options, [&](const std::string& name) { stages.begin(name); }, stages.within());
  for (const auto& w : o.warnings) std::cerr << "warning: " << w << std::endl;
  stages.begin("write");
  nlohmann::json vision = portrait_report(a.input, *pipeline, r);
  vision["picked"] = a.pick;
  const std::vector<std::string> names = write_portrait_files(out, encoded.get());
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<std::string> all_names = [&] {
    std::vector<std::string> v = names;
    v.push_back("overview.png");
    return v;
  }();
  const PlanFiles files =
      write_plan_outputs(out, options, o, a.plan.preview_px_per_mm,
                         {{"vision", vision}, {"outputs", all_names}, {"draw_runtime_ms", total_ms}});
  out.write("overview.png",
            png_bytes(overview_figure({{r.aligned, r.universal ? "photo" : "photo, aligned"},
                                       {options.raster, "sketch (" + pipeline->synthesizer().name() + ")"},
                                       {files.preview, arm_time_caption(files.report)}})));
  out.commit();

  if (a.json) std::cout << files.report.dump(2) << std::endl;
  if (const int code = report_plan_limits(o); code != exit_code::ok) return code;
  if (!a.json) {
    std::cout << (r.universal ? "no face found: universal path; " : "face aligned; ") << plan_summary_line(files.report)
              << "\n"
              << "results in " << out.dir().string() << "/ (drawing.gcode, preview.png, report.json, sketch_" << a.pick
              << ".png, ...)\n"
              << "overview: " << (out.dir() / "overview.png").string() << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_draw_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<DrawArgs>();
  CLI::App* cmd =
      app.add_subcommand("draw", "Photo to drawing in one go: sketch, plan, time-optimal trajectory and G-code");
  cmd->add_option("PHOTO", args->input, "Photo (PNG/JPEG/BMP/TIFF/WebP)")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if needed)")->required();
  cmd->add_option("--alternatives", args->portrait.alternatives, "Candidate sketches to synthesize")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  cmd->add_option("--pick", args->pick, "Which candidate to draw (1-based)")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  add_portrait_flags(cmd, args->portrait);
  add_plan_flags(cmd, args->plan);
  cmd->add_flag("--json", args->json, "Print report.json to stdout");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_draw(*args); }); });
}

}  // namespace aisketch
