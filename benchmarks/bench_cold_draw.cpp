// A cold `aisketch draw`: one new process per photo, as a user runs it, timed from exec to exit, with
// where the time went (report.json's stages; "start, files, exit" is what the process spends outside
// the report's clock: loading its libraries, writing the plan's files — the "plan: write" row — and the
// overview, and ending). Photos: the first --count of the APDrawing test photos
// under ../shared (never trained on), else the project's demo photos. The first run fills the per-user
// cache of dlib's models (vision/dlib_model_cache.hpp) and is reported apart. Targets: median ≤ 2.0 s
// (issue 21) and ≤ 0.8 s (issue 41) on 10 photos, on a quiet machine: the report names the machine's
// cores and its load average before and after the runs, and each stage's share of the median draw.
// A baseline (--baseline-args, default the libtorch runtime of the network) is drawn beside each run,
// in alternating order, so that the ratio of the two is measured under the same load. Each run's peak
// resident memory (MB) and system CPU time (s: mostly the kernel's page faults) come from wait4.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "benchmarks/report_format.hpp"
#include "core/shell_quote.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

constexpr double kTargetS = 2.0, kTightTargetS = 0.8;

struct RunUsage {
  double peak_mb = 0, system_s = 0;
};

// Wall seconds of one `draw`, or a negative number when it failed; its peak memory and system time.
double timed_draw(const std::string& bin, const fs::path& photo, const fs::path& out, const std::string& env,
                  const std::string& args = {}, RunUsage* usage = nullptr) {
  // `exec` makes the shell become aisketch, so wait4's resource usage is the draw's own.
  const std::string cmd = "exec env " + env + " " + shell_quote(bin) + " draw " + shell_quote(photo.string()) + " -o " +
                          shell_quote(out.string()) + " -q " + args + " >/dev/null 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1.0;
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  if (wait4(pid, &status, 0, &ru) != pid) return -1.0;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (usage) {
    usage->peak_mb = double(ru.ru_maxrss) / 1024.0;  // kB on Linux
    usage->system_s = double(ru.ru_stime.tv_sec) + double(ru.ru_stime.tv_usec) * 1e-6;
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? s : -1.0;
}

std::vector<fs::path> photos(const fs::path& shared, const std::string& data, std::size_t count) {
  std::vector<fs::path> out;
  const fs::path dir = shared / "corpus" / "apdrawing_test" / "photos";
  if (fs::is_directory(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".png" || ext == ".jpg") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
  }
  if (out.empty()) out = {fs::path(data) / "fixtures" / "astronaut.jpg", fs::path(data) / "fixtures" / "demo_face.jpg"};
  if (out.size() > count) out.resize(count);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Cold `aisketch draw` wall time, one new process per photo, against the 2.0 s target"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared";
  std::string bin = AISKETCH_BENCH_BINARY, out, json_out, cache, baseline_args = "--synthesis-runtime libtorch";
  std::size_t count = 10;
  int rounds = 1;
  app.add_option("--shared", shared, "The shared data folder (the photos)")->capture_default_str();
  app.add_option("--aisketch", bin, "The aisketch binary to time")->capture_default_str();
  app.add_option("--count", count, "Photos")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--rounds", rounds, "Times each photo is drawn")->check(CLI::Range(1, 100))->capture_default_str();
  app.add_option("--cache", cache,
                 "The model cache folder to use (default: a fresh one under the system's temporary folder)");
  app.add_option("--baseline-args", baseline_args,
                 "draw's options for the baseline drawn beside every run (empty: no baseline)")
      ->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here");
  app.add_option("--json", json_out, "Write every run as JSON here");
  CLI11_PARSE(app, argc, argv);

  const fs::path work = fs::temp_directory_path() / ("aisketch-bench-cold-" + std::to_string(::getpid()));
  fs::create_directories(work);
  if (cache.empty()) cache = (work / "cache").string();
  const std::string env = "AISKETCH_CACHE=" + shell_quote(cache);
  const std::vector<fs::path> list = photos(shared, AISKETCH_BENCH_DATA_DIR, count);

  double load_before[3] = {0, 0, 0}, load_after[3] = {0, 0, 0};
  if (getloadavg(load_before, 3) < 0) load_before[0] = -1;
  // The first run ever fills the model cache: timed, reported apart, not in the median.
  const double first = timed_draw(bin, list.front(), work / "first", env);
  std::cerr << "bench_cold_draw: first run (fills the model cache) " << fmt(first, 2) << " s" << std::endl;

  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> walls, base_walls, ratios, peaks, system_times;
  std::map<std::string, std::vector<double>> stages, base_stages;
  int failures = 0;
  for (int round = 0; round < rounds; ++round) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const fs::path dir = work / ("run-" + std::to_string(i)), base_dir = work / ("base-" + std::to_string(i));
      double base = -1;
      const bool base_first = !baseline_args.empty() && (round + int(i)) % 2 == 1;
      if (base_first) base = timed_draw(bin, list[i], base_dir, env, baseline_args);
      RunUsage usage;
      const double wall = timed_draw(bin, list[i], dir, env, {}, &usage);
      if (!baseline_args.empty() && !base_first) base = timed_draw(bin, list[i], base_dir, env, baseline_args);
      if (!baseline_args.empty()) {
        std::ifstream in(base_dir / "report.json");
        const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
        if (base > 0 && r.is_object()) {
          base_walls.push_back(base);
          for (const char* k : {"detect", "synthesis"})
            base_stages[std::string("sketch: ") + k].push_back(r["vision"]["runtime_ms"].value(k, 0.0) / 1000.0);
          if (wall > 0) ratios.push_back(wall / base);
        }
        fs::remove_all(base_dir);
      }
      std::cerr << "bench_cold_draw: [" << (round * list.size() + i + 1) << "/" << rounds * list.size() << "] "
                << list[i].filename().string() << " " << (wall < 0 ? std::string("FAILED") : fmt(wall, 2) + " s")
                << std::endl;
      if (wall < 0) {
        ++failures;
        continue;
      }
      std::ifstream in(dir / "report.json");
      const nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
      nlohmann::json row = {{"photo", list[i].filename().string()},
                            {"wall_s", wall},
                            {"baseline_wall_s", base},
                            {"peak_mb", usage.peak_mb},
                            {"system_s", usage.system_s}};
      peaks.push_back(usage.peak_mb);
      system_times.push_back(usage.system_s);
      if (r.is_object()) {
        const double inside = r.value("draw_runtime_ms", 0.0) / 1000.0;
        stages["start, files, exit"].push_back(wall - inside);
        for (const auto& [k, v] : r["vision"]["runtime_ms"].items())
          stages["sketch: " + k].push_back(v.get<double>() / 1000.0);
        for (const auto& [k, v] : r["runtime_ms"].items()) {
          if (k != "total") stages["plan: " + k].push_back(v.get<double>() / 1000.0);
        }
        row["report"] = {{"vision_ms", r["vision"]["runtime_ms"]},
                         {"plan_ms", r["runtime_ms"]},
                         {"draw_runtime_ms", r["draw_runtime_ms"]}};
      }
      walls.push_back(wall);
      rows.push_back(row);
      fs::remove_all(dir);
    }
  }
  fs::remove_all(work);
  if (getloadavg(load_after, 3) < 0) load_after[0] = -1;
  const unsigned cores = std::thread::hardware_concurrency();

  const double med = median(walls);
  std::ostringstream md;
  md << "# Cold `aisketch draw`\n\n"
     << "One new process per photo (" << list.size() << " photos"
     << (rounds > 1 ? " × " + std::to_string(rounds) + " rounds" : "") << "), wall time from exec to exit, " << cores
     << " cores, load average " << fmt(load_before[0], 2) << " before the runs and " << fmt(load_after[0], 2)
     << " after (1 minute); the model cache filled by one earlier run (" << fmt(first, 2) << " s). "
     << "A stage's share is its median over the median draw; the sketch's and the plan's stages overlap where they run "
        "on two threads, "
     << "so the shares need not add up to 1. \"start, files, exit\" is the time outside the report's clock: the "
        "process's start, the plan's files (the \"plan: write\" row), the overview and the exit.\n\n"
     << "| | median s | share | min s | max s |\n|---|---:|---:|---:|---:|\n"
     << "| **whole draw** | **" << fmt(med, 2) << "** | 1 | "
     << fmt(walls.empty() ? 0 : *std::min_element(walls.begin(), walls.end()), 2) << " | "
     << fmt(walls.empty() ? 0 : *std::max_element(walls.begin(), walls.end()), 2) << " |\n";
  for (const auto& [name, v] : stages) {
    md << "| " << name << " | " << fmt(median(v), 3) << " | " << fmt(med > 0 ? median(v) / med : 0.0, 3) << " | "
       << fmt(*std::min_element(v.begin(), v.end()), 3) << " | " << fmt(*std::max_element(v.begin(), v.end()), 3)
       << " |\n";
  }
  if (!walls.empty()) {
    md << "\nPeak resident memory of a draw: median " << fmt(median(peaks), 0) << " MB (max "
       << fmt(*std::max_element(peaks.begin(), peaks.end()), 0) << "); system CPU time (mostly the kernel's page "
       << "faults): median " << fmt(median(system_times), 3) << " s (max "
       << fmt(*std::max_element(system_times.begin(), system_times.end()), 3) << ").\n";
  }
  if (!base_walls.empty()) {
    md << "\nBaseline drawn beside each run (`draw " << baseline_args << "`), in alternating order: median "
       << fmt(median(base_walls), 2) << " s (min " << fmt(*std::min_element(base_walls.begin(), base_walls.end()), 2)
       << ", max " << fmt(*std::max_element(base_walls.begin(), base_walls.end()), 2) << "); ours over it, run by run: "
       << "median **" << fmt(median(ratios), 3) << "×** (min "
       << fmt(*std::min_element(ratios.begin(), ratios.end()), 3) << ", max "
       << fmt(*std::max_element(ratios.begin(), ratios.end()), 3) << "). Its stages:";
    for (const auto& [name, v] : base_stages) md << " " << name << " " << fmt(median(v), 3) << " s;";
    md << "\n";
  }
  auto verdict = [&](double target) { return std::string(med <= target && failures == 0 ? "met" : "missed"); };
  md << "\nTargets: median ≤ " << fmt(kTargetS, 1) << " s (issue 21): **" << verdict(kTargetS) << "**; median ≤ "
     << fmt(kTightTargetS, 1) << " s (issue 41): **" << verdict(kTightTargetS) << "** (" << fmt(med, 2) << " s";
  if (failures) md << ", " << failures << " runs failed";
  md << ").\n";
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  if (!json_out.empty()) {
    std::ofstream(json_out) << nlohmann::json{{"median_s", med},
                                              {"target_s", kTargetS},
                                              {"tight_target_s", kTightTargetS},
                                              {"cores", cores},
                                              {"load_before", load_before[0]},
                                              {"load_after", load_after[0]},
                                              {"first_run_s", first},
                                              {"failures", failures},
                                              {"median_peak_mb", peaks.empty() ? 0.0 : median(peaks)},
                                              {"median_system_s", system_times.empty() ? 0.0 : median(system_times)},
                                              {"runs", rows},
                                              {"baseline_args", baseline_args},
                                              {"baseline_median_s", base_walls.empty() ? 0.0 : median(base_walls)},
                                              {"median_ratio_to_baseline", ratios.empty() ? 0.0 : median(ratios)}}
                                   .dump(2)
                            << "\n";
  }
  return failures ? 1 : 0;
}
