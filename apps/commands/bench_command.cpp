#include "apps/commands/bench_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "apps/corpus/bench_summary.hpp"
#include "apps/commands/command_guard.hpp"
#include "apps/corpus/corpus_inputs.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/corpus/job_runner.hpp"
#include "apps/corpus/plan_variants.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  std::vector<std::string> inputs, settings;
  std::string outdir, from = "sketch", variants = "naive,greedy,ours", baseline, pattern;
  int jobs = 1;
  bool json = false, quiet = false;
};

int run_bench(const BenchArgs& a) {
  const InputKind kind = parse_input_kind(a.from);
  const std::vector<InputFile> inputs = collect_inputs(a.inputs, kind, a.pattern);
  const std::vector<Variant> variants = parse_variants(a.variants, a.settings);
  std::vector<std::string> labels;
  for (const auto& v : variants) labels.push_back(v.label);
  for (const Variant& v : variants) plan_options_from(v.flags, "");  // a bad setting fails once, before any work
  const std::string baseline = a.baseline.empty() ? labels.front() : a.baseline;
  if (std::find(labels.begin(), labels.end(), baseline) == labels.end())
    throw InputError("--baseline '" + baseline + "' is not one of --variants");
  std::error_code ec;
  fs::create_directories(a.outdir, ec);
  if (ec || !fs::is_directory(a.outdir)) throw InputError("cannot create the output folder '" + a.outdir + "'");

  std::vector<Job> jobs;
  for (const InputFile& in : inputs) {
    for (const Variant& v : variants) {
      jobs.push_back({in.id + " | " + v.label,
                      [in, kind, v] { return plan_row(in, kind, v); },
                      {{"input", in.id}, {"variant", v.label}}});
    }
  }
  RunnerOptions ro;
  ro.workers = a.jobs;
  ro.results = fs::path(a.outdir) / "results.jsonl";
  ro.label = "bench";
  ro.quiet = a.quiet;
  const std::vector<nlohmann::json> rows = run_jobs(jobs, ro);

  std::ofstream(fs::path(a.outdir) / "results.csv") << rows_to_csv(rows);
  const std::string md = summary_markdown(rows, labels, baseline);
  std::ofstream(fs::path(a.outdir) / "summary.md") << md;
  write_bench_plots(a.outdir, rows, labels);
  int failed = 0;
  for (const auto& r : rows) failed += !r.value("ok", false);
  if (a.json) {
    nlohmann::json j = {{"inputs", inputs.size()},
                        {"variants", labels},
                        {"rows", rows.size()},
                        {"failed", failed},
                        {"baseline", baseline}};
    for (const auto& l : labels) {
      const RatioStats r = per_input_ratio(rows, l, baseline);
      j["ratio_vs_baseline"][l] = {{"median", r.median}, {"p10", r.p10}, {"p90", r.p90}, {"inputs", r.inputs}};
    }
    std::cout << j.dump(2) << std::endl;
  } else {
    std::cout << md << "\nresults in " << a.outdir
              << "/ (results.csv, results.jsonl, summary.md; boxplot_total, breakdown, runtime_scaling as .png, .svg, "
                 "their .csv data and .gp script)"
              << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_bench_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Benchmark planner variants over folders of inputs (results.csv/jsonl, summary.md, plots)");
  cmd->add_option("CORPUS", a->inputs, "Folders (searched recursively) or files")->required();
  cmd->add_option("-o,--output", a->outdir, "Output folder; an earlier run there is resumed")->required();
  cmd->add_option("--from", a->from, "Stage to start from: photo, sketch or svg")->capture_default_str();
  cmd->add_option("--variants", a->variants, "Comma-separated: naive, greedy, ours, or label=base:key=value:…")
      ->capture_default_str();
  cmd->add_option("--set", a->settings, "key=value for every variant (repeatable; see README)");
  cmd->add_option("--baseline", a->baseline, "Variant the ratios are computed against (default: the first)");
  cmd->add_option("--pattern", a->pattern, "Only file names matching this regular expression");
  cmd->add_option("-j,--jobs", a->jobs, "Worker processes")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_bench(*a); }); });
}

}  // namespace aisketch
