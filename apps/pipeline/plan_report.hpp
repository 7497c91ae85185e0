// report.json for a plan: counts, lengths, the time split summed over the written trajectory, runtimes.
#pragma once

#include <nlohmann/json.hpp>

#include "apps/pipeline/plan_pipeline.hpp"

namespace aisketch {

nlohmann::json make_plan_report(const PlanOptions& options, const PlanOutcome& outcome);

}  // namespace aisketch
