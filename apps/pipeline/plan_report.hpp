// report.json for a plan: counts, lengths, the time split summed over the written trajectory, runtimes.
#pragma once

#include <nlohmann/json.hpp>

#include "apps/pipeline/plan_pipeline.hpp"

namespace aisketch {

nlohmann::json make_plan_report(const PlanOptions& options, const PlanOutcome& outcome);

// The `cleanup` section of report.json and strokes.json: the mode asked for, the steps it ran and
// what each did.
nlohmann::json cleanup_report(CleanupMode asked, const StrokeCleanupStats& stats);

}  // namespace aisketch
