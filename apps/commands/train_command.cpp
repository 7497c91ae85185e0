#include "apps/commands/train_command.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/commands/stop_signal.hpp"
#include "apps/pipeline/synthesis_module.hpp"
#include "apps/commands/train_config.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace {

struct TrainArgs {
  std::string config, shared, output;
  int steps = 0, threads = 0;
  double max_minutes = 0;
  bool json = false, quiet = false;
};

// One progress line every few seconds on stderr: phase, step, loss, time per step and ETA.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet) {}
  void operator()(const TrainingProgress& p) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const bool phase_changed = p.phase != last_phase_;
    if (!phase_changed && p.step != p.steps && now - last_ < std::chrono::seconds(5)) return;
    last_ = now, last_phase_ = p.phase;
    if (p.phase == "data")
      std::fprintf(stderr, "preparing photos %d/%d\n", p.step, p.steps);
    else if (p.phase == "pairs")
      std::fprintf(stderr, "preparing photo/sketch pairs %d/%d\n", p.step, p.steps);
    else if (p.phase == "train")
      std::fprintf(stderr, "step %d/%d  loss %.4g  %.2f s/step  ETA %dh%02dm\n", p.step, p.steps, p.loss,
                   p.seconds_per_step, int(p.eta_s / 3600), int(p.eta_s / 60) % 60);
    else
      std::fprintf(stderr, "%s at step %d\n", p.phase.c_str(), p.step);
  }

 private:
  bool quiet_;
  std::string last_phase_;
  std::chrono::steady_clock::time_point last_{};
};

int run_train(const TrainArgs& a) {
  TrainConfig c = load_train_config(a.config, a.shared.empty() ? shared_dir() : a.shared);
  ProgressPrinter printer(a.quiet);
  std::atomic<bool>& stop = stop_requested_on_signal();
  auto stop_requested = [&] { return stop.load(); };
  nlohmann::json report;
  auto apply_flags = [&](auto& s) {
    if (!a.output.empty()) s.output_dir = a.output;
    if (a.steps > 0) s.steps = a.steps;
    if (a.threads > 0) s.threads = a.threads;
    s.max_minutes = a.max_minutes;
  };
  std::string why;
  const SynthesisPlugin* networks = synthesis_module(&why);
  if (!networks) throw std::runtime_error(why);
  if (c.model == "adain") {
    AdainTrainingSettings& s = c.adain;
    apply_flags(s);
    const TrainingOutcome o = networks->train_adain(s, std::ref(printer), stop_requested);
    report = {{"model", "adain"},
              {"first_step", o.first_step},
              {"last_step", o.last_step},
              {"steps", s.steps},
              {"finished", o.finished},
              {"loss", o.last_loss},
              {"weights", o.weights.string()},
              {"loss_csv", (s.output_dir / "loss.csv").string()},
              {"skipped_photos", o.skipped_photos.size()}};
  } else {
    BrowTrainingSettings& s = c.eyebrow;
    apply_flags(s);
    const BrowTrainingOutcome o = networks->train_brows(s, std::ref(printer), stop_requested);
    report = {{"model", "eyebrow"},
              {"first_step", o.first_step},
              {"last_step", o.last_step},
              {"steps", s.steps},
              {"finished", o.finished},
              {"weights", o.weights.string()},
              {"train_patches", o.train_patches},
              {"held_out_patches", o.held_out_patches},
              {"held_out_l1", o.held_out_l1},
              {"held_out_f", o.held_out_f},
              {"skipped_photos", o.skipped.size()}};
  }
  if (a.json)
    std::cout << report.dump(2) << std::endl;
  else
    std::cout << "trained " << report["model"].get<std::string>() << " steps " << report["first_step"] << "→"
              << report["last_step"] << " of " << report["steps"]
              << (report["finished"].get<bool>() ? " (finished)" : " (stopped; run again to resume)") << " -> "
              << report["weights"].get<std::string>() << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_train_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd =
      app.add_subcommand("train", "Train the AdaIN sketch decoder or the local eyebrow network (resumable)");
  cmd->add_option("--config", args->config,
                  "Training configuration, e.g. data/train/global.json or data/train/eyebrow.json")
      ->required();
  cmd->add_option("--shared", args->shared, "Corpora and pretrained encoder (default: $AISKETCH_SHARED or ../shared)");
  cmd->add_option("-o,--output", args->output,
                  "Run folder (checkpoints, loss.csv, loss.png, validation grids); overrides the config");
  cmd->add_option("--steps", args->steps, "Total steps (overrides the config)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->threads, "Compute threads (overrides the config)")->check(CLI::PositiveNumber);
  cmd->add_option("--max-minutes", args->max_minutes, "Checkpoint and stop after this long; run again to resume")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", args->quiet, "No progress lines");
  cmd->add_flag("--json", args->json, "Print the outcome as JSON");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_train(*args); }); });
}

}  // namespace aisketch
