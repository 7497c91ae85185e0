# apps/: the `aisketch` binary, in four rooms, each its own library (dependencies point down):
#   commands/  one file per command, and what commands share (the error guard, progress, signals)
#   corpus/    bench, batch and tradeoff machinery: corpus inputs, planner variants, summaries, MPI shards
#   station/   the drawing station: HTTP server, SQLite job store, robot terminal and their protocol
#   pipeline/  the plan and portrait pipelines as library calls, their outputs and reports, data paths
# commands → corpus / station → pipeline → planning / vision / robot (cmake/check_layers.cmake).
add_library(aisketch_pipeline STATIC
  pipeline/data_paths.cpp
  pipeline/deferred_networks.cpp
  pipeline/model_paths.cpp
  pipeline/output_dir.cpp
  pipeline/overview_figure.cpp
  pipeline/pen_catalog.cpp
  pipeline/plan_flags.cpp
  pipeline/plan_settings.cpp
  pipeline/plan_outputs.cpp
  pipeline/plan_pipeline.cpp
  pipeline/plan_report.cpp
  pipeline/portrait_outputs.cpp
  pipeline/stroke_ranks.cpp
  pipeline/synthesis_module.cpp
  pipeline/test_card.cpp
  pipeline/time_budget.cpp
  pipeline/user_profile.cpp)
target_link_libraries(aisketch_pipeline
  PUBLIC aisketch_planning aisketch_vision aisketch_robot aisketch_solvers aisketch_io CLI11::CLI11 opencv_imgproc
  PRIVATE Threads::Threads OpenSSL::Crypto ${CMAKE_DL_LIBS})
target_compile_definitions(aisketch_pipeline PRIVATE AISKETCH_DEFAULT_DATA_DIR="${AISKETCH_DATA_DIR}" AISKETCH_DEFAULT_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  AISKETCH_DEFAULT_TORCH_MODULE_DIR="${CMAKE_BINARY_DIR}/apps")
aisketch_warnings(aisketch_pipeline)
# The networks are a module the binary loads when it needs them (pipeline/synthesis_module.hpp).
add_dependencies(aisketch_pipeline aisketch_torch)

add_library(aisketch_corpus STATIC
  corpus/bench_summary.cpp
  corpus/corpus_files.cpp
  corpus/corpus_inputs.cpp
  corpus/held_out_split.cpp
  corpus/job_runner.cpp
  corpus/mpi_shards.cpp
  corpus/plan_variants.cpp)
target_link_libraries(aisketch_corpus PUBLIC aisketch_pipeline MPI::MPI_CXX PRIVATE Threads::Threads)
aisketch_warnings(aisketch_corpus)

add_library(aisketch_station STATIC
  station/candidate_maker.cpp
  station/job_state.cpp
  station/job_store.cpp
  station/portrait_queue.cpp
  station/request_bodies.cpp
  station/robot_terminal.cpp
  station/secrets.cpp
  station/station_server.cpp
  station/terminal_protocol.cpp)
target_link_libraries(aisketch_station PUBLIC aisketch_pipeline PkgConfig::HTTPLIB SQLite::SQLite3 PRIVATE Threads::Threads OpenSSL::Crypto)
aisketch_warnings(aisketch_station)

add_library(aisketch_commands STATIC
  commands/batch_command.cpp
  commands/bench_command.cpp
  commands/calibrate_command.cpp
  commands/command_guard.cpp
  commands/draw_command.cpp
  commands/order_command.cpp
  commands/plan_command.cpp
  commands/send_command.cpp
  commands/serve_command.cpp
  commands/sketch_command.cpp
  commands/stage_progress_printer.cpp
  commands/stop_signal.cpp
  commands/strokes_command.cpp
  commands/terminal_command.cpp
  commands/tradeoff_command.cpp
  commands/train_command.cpp
  commands/train_config.cpp)
target_link_libraries(aisketch_commands PUBLIC aisketch_corpus aisketch_station PRIVATE Threads::Threads)
aisketch_warnings(aisketch_commands)

# Everything the binary links, for the tests and benchmarks that drive whole commands.
add_library(aisketch_app INTERFACE)
target_link_libraries(aisketch_app INTERFACE aisketch_commands)

add_executable(aisketch main.cpp)
target_link_libraries(aisketch PRIVATE aisketch_commands)
target_compile_definitions(aisketch PRIVATE AISKETCH_VERSION="${PROJECT_VERSION}")
aisketch_warnings(aisketch)
