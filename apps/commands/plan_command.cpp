#include "apps/commands/plan_command.hpp"

#include <iostream>
#include <memory>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_outputs.hpp"
#include "apps/commands/stage_progress_printer.hpp"
#include "apps/commands/stop_signal.hpp"

namespace aisketch {

namespace {

struct PlanArgs {
  std::string input, outdir;
  PlanFlags flags;
  bool json = false, quiet = false;
};

int run_plan(const PlanArgs& a) {
  install_interrupt_handlers();
  const PlanOptions options = plan_options_from(a.flags, a.input);
  std::vector<std::string> declared = plan_stages(input_format(options), options);
  declared.emplace_back("write");
  StageProgressPrinter stages(declared, a.quiet);
  OutputDir out(a.outdir);  // fail on an unwritable folder before the work

  PlanOutcome o = run_plan_pipeline(
      options, [&](const std::string& name) { stages.begin(name); }, stages.within());
  for (const auto& w : o.warnings) std::cerr << "warning: " << w << std::endl;

  stages.begin("write");
  const PlanFiles files = write_plan_outputs(out, options, o, a.flags.preview_px_per_mm);
  out.commit();

  if (a.json) std::cout << files.report.dump(2) << std::endl;
  if (const int code = report_plan_limits(o); code != exit_code::ok) return code;
  if (!a.json) {
    std::cout << plan_summary_line(files.report) << "\n"
              << "results in " << out.dir().string()
              << "/ (plan.svg, drawing.gcode, trajectory.json, preview.png, report.json)" << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_plan_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan a drawing from a sketch (PNG/JPEG/BMP/TIFF/WebP or SVG of paths)");
  cmd->add_option("SKETCH", args->input, "Raster line drawing or SVG")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if needed)")->required();
  add_plan_flags(cmd, args->flags);
  cmd->add_flag("--json", args->json, "Print report.json to stdout");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_plan(*args); }); });
}

}  // namespace aisketch
