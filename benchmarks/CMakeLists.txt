# Microbenchmarks (Google Benchmark) and corpus benchmarks; results are committed under results/.
add_executable(bench_kinematics bench_kinematics.cpp)
target_link_libraries(bench_kinematics PRIVATE aisketch_kinematics benchmark::benchmark)

add_executable(bench_ordering bench_ordering.cpp)
target_link_libraries(bench_ordering PRIVATE aisketch_app CLI11::CLI11)
target_compile_definitions(bench_ordering PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_plan bench_plan.cpp)
target_link_libraries(bench_plan PRIVATE aisketch_app CLI11::CLI11)
target_compile_definitions(bench_plan PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE aisketch_app CLI11::CLI11 opencv_imgcodecs)
target_compile_definitions(bench_vision PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_kernels bench_kernels.cpp ${PROJECT_SOURCE_DIR}/tests/support/synthetic_sketches.cpp)
target_include_directories(bench_kernels PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_kernels PRIVATE aisketch_planning aisketch_robot aisketch_vision aisketch_solvers opencv_imgproc opencv_ximgproc benchmark::benchmark)
target_compile_definitions(bench_kernels PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_strokes bench_strokes.cpp)
target_link_libraries(bench_strokes PRIVATE aisketch_app CLI11::CLI11)
target_compile_definitions(bench_strokes PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_synthesis bench_synthesis.cpp)
target_link_libraries(bench_synthesis PRIVATE aisketch_app aisketch_synthesis aisketch_vision_eval CLI11::CLI11 opencv_imgcodecs)
target_compile_definitions(bench_synthesis PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_firmware bench_firmware.cpp)
target_link_libraries(bench_firmware PRIVATE aisketch_app CLI11::CLI11)
target_compile_definitions(bench_firmware PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_cleanup bench_cleanup.cpp)
target_link_libraries(bench_cleanup PRIVATE aisketch_app CLI11::CLI11 opencv_imgcodecs)
target_compile_definitions(bench_cleanup PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_time_budget bench_time_budget.cpp)
target_link_libraries(bench_time_budget PRIVATE aisketch_app CLI11::CLI11)
target_compile_definitions(bench_time_budget PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}")

add_executable(bench_cold_draw bench_cold_draw.cpp)
target_include_directories(bench_cold_draw PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_cold_draw PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(bench_cold_draw PRIVATE AISKETCH_BENCH_DATA_DIR="${AISKETCH_DATA_DIR}" AISKETCH_BENCH_BINARY="$<TARGET_FILE:aisketch>")
add_dependencies(bench_cold_draw aisketch)

foreach(bench bench_kinematics bench_ordering bench_plan bench_vision bench_kernels bench_strokes bench_synthesis bench_firmware bench_time_budget bench_cold_draw bench_cleanup)
  aisketch_warnings(${bench})
endforeach()
