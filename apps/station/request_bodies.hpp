// The station's request bodies read into their structs, refusing anything malformed with
// std::invalid_argument (HTTP 400): a choice ({"candidate": N} or candidate=N) and a terminal's
// progress report. Kept apart from the server so that the fuzzer can reach them without sockets.
#pragma once

#include <string>
#include <utility>

#include "apps/station/job_store.hpp"

namespace aisketch {

// `form_value`: the form field candidate=… when the request had one, else empty.
int choice_from_body(const std::string& body, const std::string& form_value);

// The job id and the report.
std::pair<std::string, ProgressReport> progress_from_body(const std::string& body);

}  // namespace aisketch
