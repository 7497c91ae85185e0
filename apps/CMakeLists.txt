add_library(aisketch_app STATIC
  batch_command.cpp
  bench_command.cpp
  bench_summary.cpp
  command_guard.cpp
  corpus_inputs.cpp
  corpus_files.cpp
  data_paths.cpp
  deferred_networks.cpp
  output_dir.cpp
  overview_figure.cpp
  plan_pipeline.cpp
  plan_report.cpp
  plan_command.cpp
  job_runner.cpp
  model_paths.cpp
  mpi_shards.cpp
  plan_flags.cpp
  plan_variants.cpp
  plan_outputs.cpp
  send_command.cpp
  serve_command.cpp
  station/candidate_maker.cpp
  station/job_store.cpp
  station/request_bodies.cpp
  station/secrets.cpp
  station/robot_terminal.cpp
  station/station_server.cpp
  stage_progress_printer.cpp
  stop_signal.cpp
  synthesis_module.cpp
  terminal_command.cpp
  sketch_command.cpp
  draw_command.cpp
  portrait_outputs.cpp
  order_command.cpp
  strokes_command.cpp
  tradeoff_command.cpp
  train_command.cpp
  train_config.cpp)
target_link_libraries(aisketch_app PUBLIC aisketch_planning aisketch_vision aisketch_robot aisketch_solvers CLI11::CLI11 Threads::Threads MPI::MPI_CXX opencv_imgcodecs PkgConfig::HTTPLIB SQLite::SQLite3 OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_compile_definitions(aisketch_app PRIVATE AISKETCH_DEFAULT_DATA_DIR="${AISKETCH_DATA_DIR}" AISKETCH_DEFAULT_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  AISKETCH_DEFAULT_TORCH_MODULE_DIR="${CMAKE_BINARY_DIR}/apps")
aisketch_warnings(aisketch_app)

add_executable(aisketch main.cpp)
target_link_libraries(aisketch PRIVATE aisketch_app)
target_compile_definitions(aisketch PRIVATE AISKETCH_VERSION="${PROJECT_VERSION}")
aisketch_warnings(aisketch)
# The networks are a module the binary loads when it needs them (apps/synthesis_module.hpp).
add_dependencies(aisketch_app aisketch_torch)
