// Improves a tour by local search on k-nearest-neighbour candidate lists: 2-opt with stroke
// reversal, Or-opt (segments of 1–3 strokes, either way round, the "Or-3opt" move), re-anchoring of
// closed strokes and, when asked, LK-style chains of 2-opt moves (Lin–Kernighan with 2-opt
// sub-moves); then, while time is left, iterated local search with local double-bridge kicks.
#pragma once

#include <cstdint>

#include "core/progress.hpp"
#include "solvers/tour.hpp"

namespace aisketch {

// The search stops once this many kicks in a row, per stroke, have not improved the tour (and never
// before kMinStallKicks of them): on the 80 paper sketches and 12 of our portraits, 3 per stroke
// ends no worse than running the whole 200 ms budget did before the move cost was prepared, in a
// median of about 60 ms (benchmarks/results/ordering.md).
inline constexpr double kStallKicksPerStroke = 3.0;
inline constexpr long kMinStallKicks = 200;

struct LocalSearchOptions {
  int neighbours = 8;                                    // candidate list length per stroke end
  double time_limit_ms = 200.0;                          // wall-clock budget for the whole improvement
  long max_kicks = -1;                                   // iterated-local-search kicks; −1 = until the time limit
  double stall_kicks_per_stroke = kStallKicksPerStroke;  // 0: no stall stop, run to the limits above
  bool or_opt = true;                                    // false: 2-opt and flips only (the vpype --two-opt baseline)
  int lk_depth = 0;  // > 0: also LK-style chains of up to this many 2-opt steps (0: off)
  bool kicks = true;
  uint32_t seed = 1;
  StageProgress progress;  // milliseconds spent out of time_limit_ms, a few times a second; may throw to stop
};

struct LocalSearchStats {
  double start_cost = 0, end_cost = 0;
  long moves = 0, kicks = 0, kicks_accepted = 0;
  long last_improving_kick = 0;  // 1-based; 0: no kick improved the tour
  bool hit_time_limit = false;
  bool stalled = false;  // stopped because no kick improved the tour for the stall count
};

LocalSearchStats improve_tour(Tour& tour, const MoveCost& cost, const LocalSearchOptions& options);

}  // namespace aisketch
