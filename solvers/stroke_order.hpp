// One entry point for every ordering mode, with the figures that compare them: pen-up distance and
// cost, runtime, and the lower bound with the gap to it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/plan.hpp"
#include "core/progress.hpp"
#include "solvers/local_search.hpp"
#include "solvers/move_cost.hpp"

namespace aisketch {

enum class OrderMode {
  File,                // as given
  Paper,               // as extracted (the paper's raster/BFS tracing order)
  Greedy,              // nearest end next with reversal (vpype linesort)
  GreedyDistance2Opt,  // greedy, then 2-opt on distance (vpype linesort --two-opt)
  Time,                // ours: greedy, then 2-opt, Or-opt and iterated local search on pen-up time
};

OrderMode parse_order_mode(const std::string& name);  // throws std::invalid_argument listing the modes
std::string to_string(OrderMode mode);
const std::vector<std::string>& order_mode_names();

// Where Time mode's local search starts from.
enum class OrderStart {
  Nearest,     // nearest end next (greedy_steps)
  GreedyEdge,  // shortest links first, fragments chained (greedy_edge_steps)
};

OrderStart parse_order_start(const std::string& name);  // throws std::invalid_argument listing them
std::string to_string(OrderStart start);
const std::vector<std::string>& order_start_names();

// The LK chain depth the distance objective searches with, chosen on the plotter files (7k_lines,
// multi_skull) against depths 0, 2 and 5; benchmarks/results/ordering.md has its figures.
inline constexpr int kDistanceLkDepth = 3;

struct OrderOptions {
  OrderMode mode = OrderMode::Time;
  double time_limit_ms = 200.0;  // anytime budget of the whole call; the greedy construction always completes
  long max_kicks = -1;           // fix the kick count for runs that must repeat exactly
  double stall_kicks_per_stroke =
      kStallKicksPerStroke;  // stop after this many kicks per stroke without a gain; 0: never
  uint32_t seed = 1;
  OrderStart start = OrderStart::Nearest;  // Time mode: the tour the search starts from
  int lk_depth = 0;  // Time mode: LK-style chains of up to this many 2-opt steps in the search (0: off)
  bool compute_bound = true;
  double bound_time_ms = 100.0;
  std::size_t exact_up_to = 10;  // Time mode solves instances this small exactly
  StageProgress progress;        // Time mode: milliseconds of the budget spent; may throw to stop
};

struct OrderStats {
  std::string mode;
  std::size_t strokes = 0;
  double pen_up_distance = 0.0;  // from home, between strokes, back home (input units)
  double pen_up_cost = 0.0;      // the same under the move cost (seconds for PenUpTimeCost)
  double runtime_ms = 0.0;
  double bound = 0.0;  // lower bound of pen_up_cost over all orders
  std::string bound_method;
  double gap_percent = 0.0;  // (pen_up_cost − bound) / bound
  bool exact = false;
  long kicks = 0;
  long last_improving_kick = 0;  // 1-based; 0: no kick improved the tour
  bool hit_time_limit = false;
  bool stalled = false;  // the search stopped on its own, no kick having improved the tour for a while
};

// Rejects NaN or infinite coordinates, and points outside [lo, hi] when given, naming the stroke.
void validate_strokes(const std::vector<Stroke>& strokes,
                      const std::optional<std::pair<Vec2, Vec2>>& bounds = std::nullopt);

// The options `--objective distance` orders with (vpype-comparable pen-up distance): a greedy-edge
// start and LK chains, on top of the defaults. The time objective keeps the defaults, which every
// figure of plan and draw was measured with.
OrderOptions distance_order_options();

// Orders strokes from and back to home. `cost` is what Time mode minimizes and what every mode is
// measured by. Empty strokes are kept at the end.
Plan order_strokes(std::vector<Stroke> strokes, const Vec2& home, const MoveCost& cost, const OrderOptions& options,
                   OrderStats* stats = nullptr);

}  // namespace aisketch
