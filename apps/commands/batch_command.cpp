#include "apps/commands/batch_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "apps/commands/command_guard.hpp"
#include "apps/corpus/corpus_inputs.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/corpus/job_runner.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/plan_outputs.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "core/input_error.hpp"
#include "io/json_fields.hpp"

namespace aisketch {

namespace {

namespace fs = std::filesystem;

struct BatchArgs {
  std::vector<std::string> inputs, settings;
  std::string outdir, from = "sketch", pattern;
  PlanFlags plan;
  int jobs = 1;
  bool json = false, quiet = false;
};

nlohmann::json summary_of(const nlohmann::json& report) {
  nlohmann::json s;
  for (const char* k : {"strokes", "pen_lifts", "pen_down_mm"}) s[k] = report.value(k, nlohmann::json());
  s["time_s/on_arm"] = report["time_s"].value("on_arm", 0.0);
  s["time_s/planned"] = report["time_s"].value("planned", 0.0);
  return s;
}

nlohmann::json batch_row(const InputFile& in, InputKind kind, const PlanFlags& flags, const fs::path& outdir) {
  const fs::path dir = outdir / output_name_for(in.id);
  nlohmann::json row = {{"input", in.id}, {"output", dir.filename().string()}};
  if (fs::exists(dir / "report.json")) {  // done by an earlier run whose index was lost
    row.update(summary_of(read_json_file((dir / "report.json").string())));
    row["ok"] = fs::exists(dir / "drawing.gcode");
    row["skipped"] = true;
    return row;
  }
  PlanOptions options = plan_options_from(flags, in.path.string());
  PortraitResult portrait;
  if (kind == InputKind::Photo) {
    portrait = default_portrait_pipeline().run(read_photo(in.path.string()));
    options.raster = portrait.candidates.front().sketch;
  }
  PlanOutcome o = run_plan_pipeline(options);
  OutputDir out(dir);
  if (kind == InputKind::Photo) write_portrait_files(out, portrait);
  const PlanFiles files = write_plan_outputs(out, options, o, flags.preview_px_per_mm);
  out.commit();
  row.update(summary_of(files.report));
  row["ok"] = files.within_limits;
  if (!files.within_limits)
    row["error"] = "outside the robot's limits or failing the safety check: no G-code written (see report.json)";
  return row;
}

int run_batch(const BatchArgs& a, const MpiWorld& world) {
  const InputKind kind = parse_input_kind(a.from);
  const std::vector<InputFile> inputs = collect_inputs(a.inputs, kind, a.pattern);
  PlanFlags flags = a.plan;
  for (const auto& kv : a.settings) apply_setting(flags, kv);
  plan_options_from(flags, "");  // a bad profile or flag fails once, before any work
  std::error_code ec;
  fs::create_directories(a.outdir, ec);
  if (ec || !fs::is_directory(a.outdir)) throw InputError("cannot create the output folder '" + a.outdir + "'");
  const fs::path index = fs::path(a.outdir) / "batch.jsonl";
  std::vector<Job> jobs;
  for (const InputFile& in : inputs) {
    jobs.push_back({in.id,
                    [in, kind, flags, out = fs::path(a.outdir)] { return batch_row(in, kind, flags, out); },
                    {{"input", in.id}}});
  }

  std::vector<nlohmann::json> rows;
  if (world.active) {
    // Each rank takes every size-th input; rank 0 merges the rows with those of earlier runs.
    std::map<std::string, nlohmann::json> done;
    for (auto& r : read_rows(index)) done.emplace(r["key"].get<std::string>(), r);
    std::ostringstream mine;
    for (std::size_t i = std::size_t(world.rank); i < jobs.size(); i += std::size_t(world.size)) {
      if (done.count(jobs[i].key)) continue;
      mine << run_one(jobs[i]).dump() << '\n';
      if (!a.quiet) std::cerr << "[batch rank " << world.rank << "] " << jobs[i].key << "\n";
    }
    const std::vector<std::string> gathered = mpi_gather(world, mine.str());
    if (world.rank != 0) return exit_code::ok;
    for (const std::string& text : gathered) {
      std::istringstream in(text);
      for (std::string line; std::getline(in, line);) {
        if (line.empty()) continue;
        auto r = nlohmann::json::parse(line);
        done.emplace(r["key"].get<std::string>(), r);
      }
    }
    for (const Job& j : jobs) rows.push_back(done.at(j.key));
    write_rows(index, rows);
  } else {
    RunnerOptions ro;
    ro.workers = a.jobs;
    ro.results = index;
    ro.label = "batch";
    ro.quiet = a.quiet;
    rows = run_jobs(jobs, ro);
  }
  int failed = 0, skipped = 0;
  for (const auto& r : rows) failed += !r.value("ok", false), skipped += r.value("skipped", false);
  if (a.json) {
    std::cout << nlohmann::json{{"inputs", rows.size()},
                                {"failed", failed},
                                {"skipped", skipped},
                                {"ranks", world.size},
                                {"index", index.string()}}
                     .dump(2)
              << std::endl;
  } else {
    std::cout << rows.size() << " inputs: " << rows.size() - std::size_t(failed) << " planned (" << skipped
              << " already done), " << failed << " failed; index in " << index.string() << std::endl;
    for (const auto& r : rows) {
      if (!r.value("ok", false))
        std::cerr << "failed: " << r.value("input", r.value("key", "")) << ": " << r.value("error", "") << "\n";
    }
  }
  return exit_code::ok;
}

}  // namespace

void add_batch_command(CLI::App& app, int* exit_code, const MpiWorld* world) {
  auto a = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Plan every input of folders into OUTDIR/<input>/, resumable, in parallel (-j) or under mpirun");
  cmd->add_option("INPUTS", a->inputs, "Folders (searched recursively) or files")->required();
  cmd->add_option("-o,--output", a->outdir, "Output folder; inputs already done there are skipped")->required();
  cmd->add_option("--from", a->from, "photo, sketch or svg")->capture_default_str();
  cmd->add_option("--pattern", a->pattern, "Only file names matching this regular expression");
  cmd->add_option("--set", a->settings, "key=value planner setting (repeatable)");
  cmd->add_option("-j,--jobs", a->jobs, "Worker processes (ignored under mpirun: one per rank)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  add_plan_flags(cmd, a->plan);
  cmd->add_flag("--json", a->json, "Print a JSON summary");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, exit_code, world] { *exit_code = run_guarded([&] { return run_batch(*a, *world); }); });
}

}  // namespace aisketch
