// `aisketch batch INPUTS... -o DIR`: plan outputs for every input into DIR/<input>/, skipping inputs
// already done, recording failures and going on; -j worker processes, or ranks under mpirun.
#pragma once

#include <CLI/CLI.hpp>

#include "apps/corpus/mpi_shards.hpp"

namespace aisketch {

void add_batch_command(CLI::App& app, int* exit_code, const MpiWorld* world);

}  // namespace aisketch
