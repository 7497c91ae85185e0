// Planner variants for benches: naive (the paper's extractor and order, stop at every vertex),
// greedy (the same strokes in nearest-end order, as vpype + saxi), ours (fewest-trails strokes, time
// order, TOPP-RA with blended corners, overlapped lifts), each optionally with its own settings.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/corpus/corpus_inputs.hpp"
#include "apps/pipeline/plan_flags.hpp"

namespace aisketch {

struct Variant {
  std::string label;  // as it appears in results
  PlanFlags flags;
};

// "naive,greedy,ours" or with settings: "fast=ours:order_time_ms=50:timing=trapezoid". `common` are
// the --set settings applied to every variant first. Throws InputError naming a bad token.
std::vector<Variant> parse_variants(const std::string& spec, const std::vector<std::string>& common);

// Plans one input with one variant and returns its row: input, variant, every figure of report.json
// (flattened), the firmware estimate and stage runtimes.
nlohmann::json plan_row(const InputFile& input, InputKind kind, const Variant& variant);

}  // namespace aisketch
