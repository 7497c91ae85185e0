// Google Benchmark microbenchmarks of the planner's hot kernels: skeleton extraction of a portrait,
// the ordering's pen-up move costs (the planner's and firmware 4.x's, direct and prepared as the
// search uses them), the TOPP-RA timing pass of a stroke, the FCL pose check, and the
// FDoG synthesizer. Run with scripts/bench (or directly).
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "kinematics/arm_collision.hpp"
#include "kinematics/workcell.hpp"
#include "planning/raster_input.hpp"
#include "planning/thinning_tracer.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "solvers/greedy_order.hpp"
#include "solvers/move_cost.hpp"
#include "solvers/optimal_timing.hpp"
#include "tests/support/synthetic_sketches.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace {

using namespace aisketch;

const RobotProfile& profile() {
  static const RobotProfile p =
      load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  return p;
}

SketchRaster portrait_raster() {
  const Workcell cell(profile());
  return fit_to_paper(ink_mask(testing::synthetic_portrait(), 0.5), cell.paper_width_mm(), cell.paper_height_mm());
}

void BM_SkeletonStrokes(benchmark::State& state) {
  const SketchRaster sketch = portrait_raster();
  for (auto _ : state) benchmark::DoNotOptimize(extract_strokes_by_thinning(sketch));
}
BENCHMARK(BM_SkeletonStrokes)->Unit(benchmark::kMillisecond);

// A cost between points swept across the paper, each pair new.
void direct_cost_loop(benchmark::State& state, const MoveCost& cost) {
  double u = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cost(Vec2(u, 20), Vec2(140 - u, 130)));
    u = u > 130 ? 1 : u + 0.37;
  }
}
void BM_PenUpMoveCost(benchmark::State& state) { direct_cost_loop(state, PenUpTimeCost(profile())); }
BENCHMARK(BM_PenUpMoveCost);
void BM_FirmwarePenUpMoveCost(benchmark::State& state) { direct_cost_loop(state, FirmwarePenUpCost(profile())); }
BENCHMARK(BM_FirmwarePenUpMoveCost);

// The search's form of a cost: prepared for 400 stroke ends, evaluated between them.
void prepared_cost_loop(benchmark::State& state, const MoveCost& cost) {
  std::vector<Vec2> ends;
  for (int i = 0; i < 400; ++i) ends.emplace_back(5 + (i * 37) % 150, 5 + (i * 53) % 150);
  const std::unique_ptr<MoveCost> fast = cost.prepared(ends);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize((*fast)(ends[i], ends[(i * 7 + 3) % ends.size()]));
    i = (i + 1) % ends.size();
  }
}
void BM_PenUpMoveCostPrepared(benchmark::State& state) { prepared_cost_loop(state, PenUpTimeCost(profile())); }
BENCHMARK(BM_PenUpMoveCostPrepared);
void BM_FirmwarePenUpMoveCostPrepared(benchmark::State& state) {
  prepared_cost_loop(state, FirmwarePenUpCost(profile()));
}
BENCHMARK(BM_FirmwarePenUpMoveCostPrepared);

void BM_TimingPassOfThePortrait(benchmark::State& state) {
  const Workcell cell(profile());
  const Plan plan = order_greedy(extract_strokes_by_thinning(portrait_raster()), cell.home_on_paper());
  for (auto _ : state) benchmark::DoNotOptimize(time_plan_optimal(plan, profile()));
}
BENCHMARK(BM_TimingPassOfThePortrait)->Unit(benchmark::kMillisecond);

void BM_CollisionCheckPose(benchmark::State& state) {
  RobotProfile p = profile();
  Obstacle clamp;
  clamp.name = "clamp";
  clamp.min_mm = Vec3(265, 55, 0);
  clamp.max_mm = Vec3(292, 82, 10);
  p.obstacles.push_back(clamp);
  const ArmCollisionChecker checker(p);
  JointAngles q{100, 40, 20};
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.check(q));
    q.base = q.base > 150 ? 30 : q.base + 0.5;
  }
}
BENCHMARK(BM_CollisionCheckPose);

void BM_FdogSynthesis512(benchmark::State& state) {
  cv::Mat photo;
  cv::cvtColor(testing::synthetic_portrait(512, 680), photo, cv::COLOR_GRAY2BGR);
  cv::GaussianBlur(photo, photo, {0, 0}, 2.0);
  const XdogSynthesizer synth;
  for (auto _ : state) benchmark::DoNotOptimize(synth.synthesize(photo, 0));
}
BENCHMARK(BM_FdogSynthesis512)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
