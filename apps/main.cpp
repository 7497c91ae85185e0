// aisketch: photo → line portrait → time-optimal drawing for the uArm Swift Pro.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/commands/batch_command.hpp"
#include "apps/commands/bench_command.hpp"
#include "apps/commands/calibrate_command.hpp"
#include "apps/commands/draw_command.hpp"
#include "apps/corpus/mpi_shards.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "apps/commands/order_command.hpp"
#include "apps/commands/plan_command.hpp"
#include "apps/commands/send_command.hpp"
#include "apps/commands/serve_command.hpp"
#include "apps/commands/sketch_command.hpp"
#include "apps/commands/strokes_command.hpp"
#include "apps/commands/terminal_command.hpp"
#include "apps/commands/tradeoff_command.hpp"
#include "apps/commands/train_command.hpp"

int main(int argc, char** argv) {
  // Refuse decompression bombs inside OpenCV too; our own header check gives the friendly message.
  ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", "60000000", 0);
  CLI::App app{"AiSketch: turn a face photo or a sketch into a fast uArm Swift Pro drawing"};
  app.set_version_flag("--version", std::string("aisketch ") + AISKETCH_VERSION);
  app.require_subcommand(1);
  int exit_code = aisketch::exit_code::ok;
  const aisketch::MpiWorld world = aisketch::mpi_start(&argc, &argv);
  aisketch::add_draw_command(app, &exit_code);
  aisketch::add_sketch_command(app, &exit_code);
  aisketch::add_plan_command(app, &exit_code);
  aisketch::add_order_command(app, &exit_code);
  aisketch::add_strokes_command(app, &exit_code);
  aisketch::add_bench_command(app, &exit_code);
  aisketch::add_tradeoff_command(app, &exit_code);
  aisketch::add_send_command(app, &exit_code);
  aisketch::add_calibrate_command(app, &exit_code);
  aisketch::add_serve_command(app, &exit_code);
  aisketch::add_terminal_command(app, &exit_code);
  aisketch::add_train_command(app, &exit_code);
  aisketch::add_batch_command(app, &exit_code, &world);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    aisketch::mpi_finish(world);
    return code == 0 ? 0 : aisketch::exit_code::bad_input;
  }
  aisketch::mpi_finish(world);
  // Every command has written, committed and closed its files by now. What is left is tearing down
  // libtorch's and dlib's models and thread pools, which the OS does faster.
  std::fflush(nullptr);
  std::_Exit(exit_code);
}
