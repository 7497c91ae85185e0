// `aisketch bench CORPUS... -o DIR`: every input × planner variant, one row each in results.csv and
// results.jsonl, summary.md with per-input ratios against a baseline, and plots. Resumable.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_bench_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
