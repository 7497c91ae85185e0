// IK and FK throughput of the uArm model: the planner calls IK for every trajectory sample.
#include <benchmark/benchmark.h>

#include "kinematics/uarm_kinematics.hpp"

namespace {

void BM_InverseKinematics(benchmark::State& state) {
  aisketch::UarmKinematics kin{aisketch::ArmGeometry{}, aisketch::JointLimits{}};
  double x = 150.0;
  for (auto _ : state) {
    auto q = kin.inverse({x, 20.0, 0.0});
    benchmark::DoNotOptimize(q);
    x = x > 280.0 ? 150.0 : x + 0.1;
  }
}
BENCHMARK(BM_InverseKinematics);

void BM_ForwardKinematics(benchmark::State& state) {
  aisketch::UarmKinematics kin{aisketch::ArmGeometry{}, aisketch::JointLimits{}};
  aisketch::JointAngles q{90.0, 60.0, 30.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(kin.forward(q));
    q.lower = q.lower > 100.0 ? 20.0 : q.lower + 0.01;
  }
}
BENCHMARK(BM_ForwardKinematics);

}  // namespace

BENCHMARK_MAIN();
