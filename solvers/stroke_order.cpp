#include "solvers/stroke_order.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/named_enum.hpp"
#include "solvers/exact_order.hpp"
#include "solvers/greedy_edge_order.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/local_search.hpp"
#include "solvers/order_bound.hpp"
#include "solvers/tour.hpp"

namespace aisketch {

const std::vector<std::string>& order_mode_names() {
  static const std::vector<std::string> names = {"file", "paper", "greedy", "greedy-distance+2opt", "time"};
  return names;
}

OrderMode parse_order_mode(const std::string& name) {
  return parse_named<OrderMode>(name, order_mode_names(), "order");
}

std::string to_string(OrderMode mode) { return order_mode_names().at(std::size_t(mode)); }

const std::vector<std::string>& order_start_names() {
  static const std::vector<std::string> names = {"nearest", "greedy-edge"};
  return names;
}

OrderStart parse_order_start(const std::string& name) {
  return parse_named<OrderStart>(name, order_start_names(), "order start");
}

std::string to_string(OrderStart start) { return order_start_names().at(std::size_t(start)); }

OrderOptions distance_order_options() {
  OrderOptions o;
  o.start = OrderStart::GreedyEdge;
  o.lk_depth = kDistanceLkDepth;
  return o;
}

void validate_strokes(const std::vector<Stroke>& strokes, const std::optional<std::pair<Vec2, Vec2>>& bounds) {
  for (std::size_t i = 0; i < strokes.size(); ++i)
    for (const Vec2& p : strokes[i].points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw std::invalid_argument("stroke " + std::to_string(i) + " has a coordinate that is not finite");
      if (bounds && (p.x() < bounds->first.x() || p.y() < bounds->first.y() || p.x() > bounds->second.x() ||
                     p.y() > bounds->second.y())) {
        std::ostringstream os;
        os << "stroke " << i << " leaves the paper at (" << p.x() << ", " << p.y() << ")";
        throw std::invalid_argument(os.str());
      }
    }
}

namespace {

// Every point a move can start or end at: home, the ends of open strokes, every vertex of closed ones.
std::vector<Vec2> move_ends(const std::vector<Stroke>& strokes, const Vec2& home) {
  std::vector<Vec2> out = {home};
  for (const Stroke& s : strokes) {
    if (s.points.empty()) continue;
    if (s.closed) {
      out.insert(out.end(), s.points.begin(), s.points.end());
    } else {
      out.push_back(s.points.front());
      out.push_back(s.points.back());
    }
  }
  return out;
}

}  // namespace

Plan order_strokes(std::vector<Stroke> strokes, const Vec2& home, const MoveCost& given_cost, const OrderOptions& o,
                   OrderStats* stats) {
  validate_strokes(strokes);
  const auto t0 = std::chrono::steady_clock::now();
  Plan plan;
  plan.home_mm = home;
  plan.strokes = std::move(strokes);
  const std::unique_ptr<MoveCost> fast_cost =
      o.mode == OrderMode::Time ? given_cost.prepared(move_ends(plan.strokes, home)) : nullptr;
  const MoveCost& cost = fast_cost ? *fast_cost : given_cost;
  std::vector<PlanStep> steps, empty;
  std::size_t drawable = 0;
  for (std::size_t i = 0; i < plan.strokes.size(); ++i) {
    if (plan.strokes[i].points.empty())
      empty.push_back({i, false, 0});
    else
      ++drawable;
  }
  OrderStats s;
  s.mode = to_string(o.mode);
  s.strokes = drawable;
  switch (o.mode) {
    case OrderMode::File:
    case OrderMode::Paper:
      for (std::size_t i = 0; i < plan.strokes.size(); ++i)
        if (!plan.strokes[i].points.empty()) steps.push_back({i, false, 0});
      break;
    case OrderMode::Greedy: steps = greedy_steps(plan.strokes, home); break;
    case OrderMode::GreedyDistance2Opt: {
      Tour tour(plan.strokes, home, greedy_steps(plan.strokes, home));
      LocalSearchOptions ls;
      ls.or_opt = false;
      ls.kicks = false;
      ls.time_limit_ms = std::max(o.time_limit_ms, 60000.0);  // run to the 2-opt local optimum
      improve_tour(tour, DistanceCost(), ls);
      steps = tour.steps();
      break;
    }
    case OrderMode::Time: {
      if (drawable <= std::min(o.exact_up_to, kExactOrderMaxStrokes)) {
        steps = exact_order(plan.strokes, home, cost).steps;
        s.exact = true;
        break;
      }
      Tour tour(
          plan.strokes, home,
          o.start == OrderStart::GreedyEdge ? greedy_edge_steps(plan.strokes, home) : greedy_steps(plan.strokes, home));
      LocalSearchOptions ls;
      // The budget covers the whole call: construction is never cut short, the search gets the rest.
      ls.time_limit_ms =
          std::max(0.0, o.time_limit_ms -
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      ls.max_kicks = o.max_kicks;
      ls.stall_kicks_per_stroke = o.stall_kicks_per_stroke;
      ls.lk_depth = o.lk_depth;
      if (o.progress) {
        // The search's own budget is what construction left: report against the whole call's.
        const double before_ms = o.time_limit_ms - ls.time_limit_ms;
        ls.progress = [&o, before_ms](std::size_t done, std::size_t) {
          o.progress(std::size_t(std::min(o.time_limit_ms, before_ms + double(done))), std::size_t(o.time_limit_ms));
        };
      }
      ls.seed = o.seed;
      const LocalSearchStats r = improve_tour(tour, cost, ls);
      s.kicks = r.kicks;
      s.last_improving_kick = r.last_improving_kick;
      s.hit_time_limit = r.hit_time_limit;
      s.stalled = r.stalled;
      steps = tour.steps();
      break;
    }
  }
  s.runtime_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const Tour final_tour(plan.strokes, home, steps);
  s.pen_up_distance = final_tour.total_distance();
  s.pen_up_cost = final_tour.total(cost);
  if (o.compute_bound && drawable > 0) {
    if (s.exact) {
      s.bound = s.pen_up_cost;
      s.bound_method = "exact";
    } else {
      BoundOptions bo;
      bo.time_limit_ms = o.bound_time_ms;
      bo.upper_bound = s.pen_up_cost;
      const OrderBound b = order_lower_bound(plan.strokes, home, cost, bo);
      s.bound = b.value;
      s.bound_method = b.method;
    }
    s.gap_percent = s.bound > 0 ? 100.0 * (s.pen_up_cost - s.bound) / s.bound : 0.0;
  }
  plan.steps = std::move(steps);
  plan.steps.insert(plan.steps.end(), empty.begin(), empty.end());
  check_permutation(plan.steps, plan.strokes);
  connect_pen_up_moves(plan);
  if (stats) *stats = s;
  return plan;
}

}  // namespace aisketch
