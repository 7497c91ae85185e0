#include "apps/commands/order_command.hpp"

#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "apps/commands/command_guard.hpp"
#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/pipeline/output_dir.hpp"
#include "core/named_enum.hpp"
#include "io/json_fields.hpp"
#include "core/input_error.hpp"
#include "io/svg_reader.hpp"
#include "io/svg_writer.hpp"
#include "solvers/stroke_order.hpp"

namespace aisketch {

namespace {

// --objective: what the 'time' mode minimizes.
enum class OrderObjective { Time, Distance };
const std::vector<std::string>& order_objective_names() {
  static const std::vector<std::string> names{"time", "distance"};
  return names;
}

struct OrderArgs {
  std::string input, output, order = "time", objective = "time", robot = kDefaultRobot;
  double time_ms = OrderOptions{}.time_limit_ms, stall = OrderOptions{}.stall_kicks_per_stroke, stroke_width = -1.0;
  std::vector<double> home{0.0, 0.0};
  uint32_t seed = 1;
  bool json = false, quiet = false;
};

// Pen-up distance between consecutive paths only (how vpype's `stat` reports it).
double between_paths_distance(const Plan& plan) {
  double d = 0;
  for (std::size_t k = 1; k + 1 < plan.moves.size(); ++k) d += (plan.moves[k].to - plan.moves[k].from).norm();
  return d;
}

int run_order(const OrderArgs& a) {
  const SvgDocument doc = read_svg(a.input);
  const RobotProfile profile = load_robot_profile(resolve_robot_profile(a.robot));
  const OrderObjective objective =
      parse_named<OrderObjective, InputError>(a.objective, order_objective_names(), "--objective");
  // Pen-up distance, the vpype-comparable figure, gets a greedy-edge start and LK chains.
  OrderOptions options = objective == OrderObjective::Distance ? distance_order_options() : OrderOptions{};
  try {
    options.mode = parse_order_mode(a.order);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("--") + e.what());
  }
  options.time_limit_ms = a.time_ms;
  options.stall_kicks_per_stroke = a.stall;
  options.seed = a.seed;
  // The document is not placed on the arm, so the time model uses the profile's Cartesian caps only.
  const PenUpTimeCost time_mm(profile, false);
  const DistanceCost distance;
  const ScaledCost time_units(time_mm, doc.mm_per_user_unit);
  const bool by_time = objective == OrderObjective::Time;
  const MoveCost& cost = by_time ? static_cast<const MoveCost&>(time_units) : distance;
  if (!a.quiet)
    std::cerr << "ordering " << doc.strokes.size() << " paths (" << a.order << ", " << a.objective << ")" << std::endl;
  OrderStats stats;
  Plan plan;
  try {
    plan = order_strokes(doc.strokes, Vec2(a.home[0], a.home[1]), cost, options, &stats);
  } catch (const std::invalid_argument& e) {
    throw InputError("'" + a.input + "': " + e.what());
  }

  const std::filesystem::path out_path(a.output);
  OutputDir out(out_path.has_parent_path() ? out_path.parent_path() : std::filesystem::path("."));
  const double width = a.stroke_width > 0 ? a.stroke_width : 0.3 / doc.mm_per_user_unit;
  out.write(out_path.filename().string(),
            plan_to_svg_document(plan, doc.width_attr, doc.height_attr, doc.viewbox_attr, width));
  out.commit();

  nlohmann::json report = {
      {"input", a.input},
      {"output", a.output},
      {"paths", stats.strokes},
      {"distance_unit", "document user units"},
      {"mm_per_unit", doc.mm_per_user_unit},
      {"order", stats.mode},
      {"objective", a.objective},
      {"search", {{"start", to_string(options.start)}, {"lk_depth", options.lk_depth}}},
      // The cost the order was searched under, named: the document is not placed on an arm, so not the
      // firmware's time that `plan` and `draw` order by.
      {"cost", by_time ? "planned pen-up move time under the profile's Cartesian caps (lift, transit, drop)"
                       : "pen-up distance"},
      {"pen_lifts", stats.strokes},
      {"pen_up_distance", stats.pen_up_distance},
      {"pen_up_distance_between_paths", between_paths_distance(plan)},
      {"pen_up_cost", stats.pen_up_cost},
      {"pen_up_cost_unit", by_time ? "s" : "user units"},
      {"lower_bound", stats.bound},
      {"bound_method", stats.bound_method},
      {"gap_percent", stats.gap_percent},
      {"exact", stats.exact},
      {"kicks", stats.kicks},
      {"hit_time_limit", stats.hit_time_limit},
      {"stalled", stats.stalled},
      {"runtime_ms", stats.runtime_ms},
  };
  if (a.json)
    std::cout << report.dump(2) << std::endl;
  else
    std::cout << "ordered " << stats.strokes << " paths: pen-up "
              << report["pen_up_distance_between_paths"].get<double>() << " between paths, cost " << stats.pen_up_cost
              << " " << report["pen_up_cost_unit"].get<std::string>() << " (bound " << stats.bound << ", gap "
              << stats.gap_percent << "%) in " << stats.runtime_ms << " ms -> " << a.output << std::endl;
  return exit_code::ok;
}

}  // namespace

void add_order_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<OrderArgs>();
  CLI::App* cmd = app.add_subcommand("order", "Reorder the paths of an SVG to cut pen-up time (units kept)");
  cmd->add_option("IN", args->input, "SVG of paths")->required();
  cmd->add_option("-o,--output", args->output, "Output SVG")->required();
  cmd->add_option("--order", args->order, "file, greedy, greedy-distance+2opt or time")->capture_default_str();
  cmd->add_option("--objective", args->objective, "What 'time' mode minimizes: time or distance")
      ->capture_default_str();
  cmd->add_option("--order-time-ms", args->time_ms, "Time budget of the search")
      ->check(CLI::Range(0.0, 600000.0))
      ->capture_default_str();
  cmd->add_option("--order-stall", args->stall,
                  "Stop after this many kicks per path without a gain (0: run to the budget)")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the search")->capture_default_str();
  cmd->add_option("--home", args->home, "Start and end point X Y in the document's user units")
      ->expected(2)
      ->capture_default_str();
  cmd->add_option("--robot", args->robot, "Robot profile whose pen-up caps define time")->capture_default_str();
  cmd->add_option("--stroke-width", args->stroke_width,
                  "Stroke width of the written paths in user units (default 0.3 mm)");
  cmd->add_flag("--json", args->json, "Print the figures as JSON");
  cmd->add_flag("-q,--quiet", args->quiet, "No progress on stderr");
  cmd->callback([args, exit_code] { *exit_code = run_guarded([&] { return run_order(*args); }); });
}

}  // namespace aisketch
