// `aisketch plan SKETCH -o OUTDIR`: registers the subcommand and runs it.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

// Adds the subcommand; *exit_code is set when it runs.
void add_plan_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
