// Ordering benchmark (issue: time-aware TSP): every order mode on the plotter benchmark SVGs and on
// the strokes of the AiSketcher sketches, the local search's gap to the exact optimum on small
// random instances, and runtime scaling on 1k…100k random strokes. Prints Markdown; --out writes it.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/ink_mask.hpp"
#include "apps/corpus/corpus_files.hpp"
#include "benchmarks/report_format.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/workcell.hpp"
#include "planning/raster_input.hpp"
#include "io/svg_reader.hpp"
#include "planning/thinning_tracer.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "solvers/exact_order.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/stroke_order.hpp"
#include "solvers/tour.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

// The order plan and draw run for a firmware 4.x profile, under its own cost.
constexpr const char* kFirmwareRow = "time (firmware 4.10 cost, as plan orders)";
// The same searches from a greedy-edge start with LK chains, as `--objective distance` orders.
constexpr const char* kLkRow = "time (greedy-edge start, LK chains)";
constexpr const char* kFirmwareLkRow = "time (firmware 4.10 cost, greedy-edge start, LK chains)";

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double between_paths(const std::vector<Stroke>& strokes, const std::vector<PlanStep>& steps) {
  Tour t(strokes, Vec2(0, 0), steps);
  double d = 0;
  for (long k = 0; k + 1 < long(steps.size()); ++k) d += (t.exit(k) - t.entry(k + 1)).norm();
  return d;
}

struct Variant {
  std::string name;
  OrderMode mode;
  bool distance_objective;
  double time_ms;
};

// What every section shares: the robot, its costs, the order modes, and the options.
struct Bench {
  std::string shared;
  double time_ms = 200;
  bool quick = false;
  RobotProfile profile;
  Workcell cell;
  PenUpTimeCost time_cost;
  PenUpTimeCost cart_time;  // documents are not placed on the arm: Cartesian caps only
  DistanceCost distance;
  std::vector<Variant> variants;

  Bench(std::string shared_dir, double time_limit_ms, bool quick_run, RobotProfile p)
      : shared(std::move(shared_dir)),
        time_ms(time_limit_ms),
        quick(quick_run),
        profile(std::move(p)),
        cell(profile),
        time_cost(profile),
        cart_time(profile, false),
        variants{{"file", OrderMode::File, false, 0},
                 {"greedy", OrderMode::Greedy, false, 0},
                 {"greedy-distance+2opt", OrderMode::GreedyDistance2Opt, false, 0},
                 {"time", OrderMode::Time, false, time_limit_ms},
                 {"time (distance objective, 900 ms)", OrderMode::Time, true, 900}} {}
};

// Every mode on the plotter SVGs, against vpype's published figures.
void plotter_section(const Bench& b, std::ostringstream& md) {
  md << "## Plotter benchmark SVGs (../shared/corpus/plotter_svg)\n\n"
        "Pen-up distance in the files' px, between consecutive paths (as vpype `stat` counts it); pen-up time in s "
        "with the "
        "profile's Cartesian caps; `greedy (vpype start)` keeps the first path first, as vpype's linesort does.\n\n"
        "| file | paths | mode | pen-up distance | vs vpype | pen-up time s | bound s | gap % | runtime ms "
        "|\n|---|---|---|---|---|---|---|---|---|\n";
  const std::map<std::string, std::pair<double, double>> vpype = {
      {"7k_lines", {19474, 15421}}, {"multi_skull", {41057, 30725}}, {"500_polylines", {14114, 10837}}};
  for (const std::string name : {"7k_lines", "multi_skull", "500_polylines"}) {
    const fs::path path = fs::path(b.shared) / "corpus/plotter_svg" / (name + ".svg");
    if (!fs::exists(path)) {
      md << "| " << name << " | (absent) |||||||\n";
      continue;
    }
    const SvgDocument doc = read_svg(path.string());
    const ScaledCost t_units(b.cart_time, doc.mm_per_user_unit);
    {
      const auto t0 = std::chrono::steady_clock::now();
      const auto steps = greedy_steps(doc.strokes, doc.strokes.front().points.front(), 0);
      const double ms = ms_since(t0);
      const double d = between_paths(doc.strokes, steps);
      md << "| " << name << " | " << doc.strokes.size() << " | greedy (vpype start) | " << fmt(d, 0) << " | "
         << fmt(d / vpype.at(name).first, 3) << " × greedy | | | | " << fmt(ms) << " |\n";
    }
    for (const Variant& v : b.variants) {
      OrderOptions o = v.distance_objective ? distance_order_options() : OrderOptions{};
      o.mode = v.mode;
      o.time_limit_ms = v.time_ms;
      o.bound_time_ms = 200;
      OrderStats s;
      const Plan p = order_strokes(doc.strokes, Vec2(0, 0),
                                   v.distance_objective ? static_cast<const MoveCost&>(b.distance) : t_units, o, &s);
      const double d = between_paths(p.strokes, p.steps);
      const double t = Tour(p.strokes, Vec2(0, 0), p.steps).total(t_units);
      const std::string vs = fmt(d / vpype.at(name).second, 3) + " × 2-opt";
      md << "| " << name << " | " << doc.strokes.size() << " | " << v.name << " | " << fmt(d, 0) << " | " << vs << " | "
         << fmt(t, 1) << " | " << (v.distance_objective ? "" : fmt(s.bound, 1)) << " | "
         << (v.distance_objective ? "" : fmt(s.gap_percent, 2)) << " | " << fmt(s.runtime_ms) << " |\n";
    }
    std::cerr << name << " done\n";
  }
}

// Every mode on the thinned strokes of the AiSketcher sketches, from home.
void aisketcher_section(const Bench& b, std::ostringstream& md) {
  std::vector<fs::path> sketches = aisketcher_sketches(b.shared);
  if (b.quick && sketches.size() > 20) sketches.resize(20);
  md << "\n## AiSketcher sketches (" << sketches.size()
     << " sketches, thinning extractor, default profile from home)\n\n"
        "Medians over sketches; ratios are per sketch against `greedy`, then the median. Pen-up time with lifts "
        "overlapped "
        "(the default timing); `sequential` repeats `time` under the lift + transit + drop model; `no stall stop` runs "
        "`time` to "
        "its whole budget instead of stopping once its kicks stall. The cost is the planner's pen-up move model "
        "(`PenUpTimeCost`, what `aisketch order` minimizes); `plan` and `draw` order a firmware 4.x drawing by the "
        "firmware's own time for the written lift, hop and drop (`FirmwarePenUpCost`): the `firmware 4.10 cost` rows, "
        "their time under that cost (no ratio: another clock). The `greedy-edge start, LK chains` rows search as "
        "`--objective distance` does (not the time objective's default).\n\n"
        "| mode | pen-up time s | ratio | pen-up distance mm | gap to bound % | runtime ms "
        "|\n|---|---|---|---|---|---|\n";
  std::map<std::string, std::vector<double>> time_s, dist, gap, rt, ratio;
  std::vector<double> stall_over_whole;  // the stall stop's pen-up time over the whole budget's, per sketch
  const PenUpTimeCost sequential(b.profile, true, false);
  std::optional<FirmwarePenUpCost> board;
  if (FirmwarePenUpCost::applies_to(b.profile)) board.emplace(b.profile);
  for (const auto& path : sketches) {
    const SketchRaster r =
        fit_to_paper(ink_mask(read_gray_image(path.string()), 0.5), b.cell.paper_width_mm(), b.cell.paper_height_mm());
    const auto strokes = extract_strokes_by_thinning(r);
    double greedy_time = 0;
    std::map<std::string, double> seq;
    // Rows 7 and 8 search with the distance objective's start and LK chains (not the default).
    for (std::size_t vi = 0; vi < 9; ++vi) {
      if ((vi == 6 || vi == 8) && !board) continue;
      const Variant& v = vi < 4 ? b.variants[vi] : b.variants[3];
      const MoveCost& cost = vi == 4              ? static_cast<const MoveCost&>(sequential)
                             : vi == 6 || vi == 8 ? static_cast<const MoveCost&>(*board)
                                                  : static_cast<const MoveCost&>(b.time_cost);
      OrderOptions o = vi >= 7 ? distance_order_options() : OrderOptions{};
      o.mode = v.mode == OrderMode::File ? OrderMode::Paper : v.mode;
      o.time_limit_ms = v.time_ms;
      if (vi == 5) o.stall_kicks_per_stroke = 0;
      OrderStats s;
      order_strokes(strokes, b.cell.home_on_paper(), cost, o, &s);
      if (v.mode == OrderMode::Greedy) greedy_time = s.pen_up_cost;
      const std::string key = vi == 0   ? "paper"
                              : vi == 4 ? "time (sequential lifts)"
                              : vi == 5 ? "time (no stall stop)"
                              : vi == 6 ? kFirmwareRow
                              : vi == 7 ? kLkRow
                              : vi == 8 ? kFirmwareLkRow
                                        : v.name;
      time_s[key].push_back(s.pen_up_cost);
      dist[key].push_back(s.pen_up_distance);
      gap[key].push_back(s.gap_percent);
      rt[key].push_back(s.runtime_ms);
    }
    for (auto& [k, v] : time_s)
      if (k != "time (sequential lifts)" && k != kFirmwareRow && k != kFirmwareLkRow)
        ratio[k].push_back(v.back() / greedy_time);
    stall_over_whole.push_back(time_s["time"].back() / time_s["time (no stall stop)"].back());
  }
  for (const std::string k : {"paper", "greedy", "greedy-distance+2opt", "time", "time (no stall stop)",
                              "time (sequential lifts)", kLkRow, kFirmwareRow, kFirmwareLkRow}) {
    if (time_s[k].empty()) continue;
    md << "| " << k << " | " << fmt(median(time_s[k])) << " | " << (ratio[k].empty() ? "" : fmt(median(ratio[k]), 3))
       << " | " << fmt(median(dist[k]), 0) << " | " << fmt(median(gap[k]), 2) << " | " << fmt(median(rt[k]), 1)
       << " |\n";
  }
  if (!stall_over_whole.empty()) {
    md << "\nThe stall stop against the whole " << fmt(b.time_ms, 0) << " ms budget, pen-up time per sketch: median "
       << fmt(median(stall_over_whole), 4) << " ×, worst "
       << fmt(*std::max_element(stall_over_whole.begin(), stall_over_whole.end()), 4) << " ×, best "
       << fmt(*std::min_element(stall_over_whole.begin(), stall_over_whole.end()), 4) << " ×.\n";
  }
  std::cerr << "aisketcher done\n";
}

// The time mode's local search against Held-Karp on small random instances.
void exact_gap_section(const Bench& b, std::ostringstream& md) {
  {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 160);
    double sum = 0, worst = 0;
    int optimal = 0;
    const int instances = 200;
    for (int i = 0; i < instances; ++i) {
      std::vector<Stroke> strokes(std::size_t(std::uniform_int_distribution<int>(6, 11)(rng)));
      for (auto& s : strokes) {
        s.closed = std::bernoulli_distribution(0.2)(rng);
        const Vec2 c(u(rng), u(rng));
        for (int k = 0, m = s.closed ? 5 : 3; k < m; ++k) s.points.push_back(c + Vec2(u(rng), u(rng)) * 0.1);
      }
      const double best = exact_order(strokes, b.cell.home_on_paper(), b.time_cost).cost;
      OrderOptions o;
      o.exact_up_to = 0;
      o.time_limit_ms = 20;
      o.compute_bound = false;
      OrderStats s;
      order_strokes(strokes, b.cell.home_on_paper(), b.time_cost, o, &s);
      const double g = (s.pen_up_cost - best) / best;
      sum += g;
      worst = std::max(worst, g);
      optimal += g < 1e-9;
    }
    md << "\n## Gap of the time mode's local search to the exact optimum\n\n"
       << instances << " random instances of 6–11 strokes (20% closed), exact Held–Karp DP as reference: mean gap "
       << fmt(100 * sum / instances, 3) << " %, worst " << fmt(100 * worst, 2) << " %, optimal in " << optimal << " of "
       << instances << ".\n";
  }
}

// Construction and search runtime on 1k...100k random strokes.
void scaling_section(const Bench& b, std::ostringstream& md) {
  md << "\n## Scaling on random strokes (uniform on the paper, 2-point lines)\n\n"
        "| strokes | greedy construction ms | time mode total ms (budget "
     << b.time_ms << ") | pen-up time vs greedy |\n|---|---|---|---|\n";
  for (int n : b.quick ? std::vector<int>{1000, 10000} : std::vector<int>{1000, 10000, 100000}) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0, 160), d(-2, 2);
    std::vector<Stroke> strokes{std::size_t(n)};
    for (auto& s : strokes) {
      const Vec2 a(u(rng), u(rng));
      s.points = {a, a + Vec2(d(rng), d(rng))};
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto steps = greedy_steps(strokes, b.cell.home_on_paper());
    const double greedy_ms = ms_since(t0);
    const double greedy_cost = Tour(strokes, b.cell.home_on_paper(), steps).total(b.time_cost);
    OrderOptions o;
    o.time_limit_ms = b.time_ms;
    o.compute_bound = false;
    OrderStats s;
    order_strokes(strokes, b.cell.home_on_paper(), b.time_cost, o, &s);
    md << "| " << n << " | " << fmt(greedy_ms) << " | " << fmt(s.runtime_ms) << " | "
       << fmt(s.pen_up_cost / greedy_cost, 3) << " |\n";
    std::cerr << n << " done\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Ordering benchmark: modes, gaps and scaling"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared";
  std::string out, profile_path = std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json";
  double time_ms = 200;
  bool quick = false;
  app.add_option("--shared", shared, "Folder with the corpora")->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here");
  app.add_option("--robot", profile_path, "Robot profile")->capture_default_str();
  app.add_option("--order-time-ms", time_ms, "Budget of the time mode")->capture_default_str();
  app.add_flag("--quick", quick, "Fewer sketches and no 100k instance");
  CLI11_PARSE(app, argc, argv);

  const Bench bench(shared, time_ms, quick, load_robot_profile(profile_path));
  std::ostringstream md;
  md << "# Ordering benchmark\n\nProfile: " << bench.profile.name << ". Time mode budget " << time_ms
     << " ms. Pen-up time includes lift and drop (" << fmt(bench.time_cost.lift_and_drop_seconds(), 3)
     << " s per move, overlapped with the sideways move once the pen is " << bench.profile.pen_clearance_mm
     << " mm up).\n\n";
  plotter_section(bench, md);
  aisketcher_section(bench, md);
  exact_gap_section(bench, md);
  scaling_section(bench, md);

  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
