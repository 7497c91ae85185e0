// `aisketch tradeoff CORPUS -o DIR --sweep detail=0.02:0.5:8 [--sweep min_stroke_mm=…]`: drawing time
// against fidelity (F-score of the drawn strokes against the sketch) over a grid of detail knobs, with
// the Pareto front marked, per portrait and over the corpus.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace aisketch {

// "key=lo:hi:n" (n evenly spaced values) or "key=v1,v2,…". Throws InputError for an empty range.
std::pair<std::string, std::vector<double>> parse_sweep(const std::string& spec);

// Indices of the points not dominated (less time and at least as much fidelity, or the reverse).
std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& time_and_fidelity);

void add_tradeoff_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
