# Microbenchmarks (Google Benchmark); corpus benchmarks run through `aisketch bench` (see README).
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE aisketch_kinematics benchmark::benchmark)
