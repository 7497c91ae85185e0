#include "apps/commands/sketch_command.hpp"

#include <iostream>
#include <memory>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "vision/memory_reuse.hpp"

namespace aisketch {

namespace {

struct SketchArgs {
  std::string input, outdir;
  PortraitFlags portrait;
  bool json = false, quiet = false;
};

int run_sketch(const SketchArgs& a) {
  reuse_freed_memory();  // one photo per process: keep libtorch's freed activations for reuse
  auto say = [&](const std::string& line) {
    if (!a.quiet) std::cerr << line << std::endl;
  };
  say("[1/3] load models and photo");
  const cv::Mat photo = read_photo(a.input);  // a bad photo is refused before the models load
  const auto pipeline = make_portrait_pipeline(a.portrait);
  OutputDir out(a.outdir);
  say("[2/3] detect, align, parse, synthesize " + std::to_string(a.portrait.alternatives) + " candidate(s)");
  const PortraitResult r = pipeline->run(photo);
  say("[3/3] write");
  std::vector<std::string> names = write_portrait_files(out, r);
  nlohmann::json report = portrait_report(a.input, *pipeline, r);
  names.push_back("sketch.json");
  report["outputs"] = names;
  out.write("sketch.json", report.dump(2) + "\n");
  out.commit();
  if (a.json) {
    std::cout << report.dump(2) << std::endl;
  } else {
    std::cout << (r.universal ? "no face found: universal path (picture synthesized as it is)"
                              : "face found and aligned")
              << "; " << r.candidates.size() << " candidate sketch(es) -> " << out.dir().string() << "/" << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_sketch_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<SketchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sketch", "Turn a photo into candidate line sketches (with the aligned photo, parsing and M' masks)");
  cmd->add_option("PHOTO", args->input, "Photo (PNG/JPEG/BMP/TIFF/WebP)")->required();
  cmd->add_option("-o,--output", args->outdir, "Output folder (created if needed)")->required();
  cmd->add_option("--alternatives", args->portrait.alternatives, "Number of candidate sketches (styles in turn)")
      ->check(CLI::Range(1, 12))
      ->capture_default_str();
  add_portrait_flags(cmd, args->portrait);
  cmd->add_flag("--json", args->json, "Print sketch.json to stdout");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_sketch(*args); }); });
}

}  // namespace aisketch
