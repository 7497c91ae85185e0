// The station's request bodies read into their structs, refusing anything malformed with
// std::invalid_argument (HTTP 400): a choice ({"candidate": N} or candidate=N), an upload's drawing
// time and a terminal's progress report. Kept apart from the server so that the fuzzer can reach
// them without sockets.
#pragma once

#include <string>
#include <utility>

#include "apps/station/job_store.hpp"

namespace aisketch {

// `form_value`: the form field candidate=… when the request had one, else empty.
int choice_from_body(const std::string& body, const std::string& form_value);

// What a user may ask for as an upload's time_budget (seconds on the arm), besides full detail.
constexpr double kMinTimeBudgetS = 5.0;
constexpr double kMaxTimeBudgetS = 3600.0;

// An upload's `time_budget` field: "full" or 0 for full detail (returns 0), else seconds on the arm
// as a plain decimal (45, 60.5) within [kMinTimeBudgetS, kMaxTimeBudgetS].
double time_budget_from_field(const std::string& text);

// The job id and the report.
std::pair<std::string, ProgressReport> progress_from_body(const std::string& body);

}  // namespace aisketch
