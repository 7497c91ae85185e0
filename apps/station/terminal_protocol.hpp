// The wire format between the station server and its robot terminals, JSON over HTTP:
//   POST /api/terminals/NAME/next      → 200 with an Assignment, or 204 when there is nothing to draw
//   POST /api/terminals/NAME/progress  ← a ProgressMessage; → {"cancel": true} when the arm must stop
// Both sides write and read these bodies only through the functions here.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "apps/station/job_store.hpp"

namespace aisketch {

struct ProgressMessage {
  std::string job;
  ProgressReport report;
};

nlohmann::json to_json(const Assignment& assignment);
// Throws std::invalid_argument naming a missing or mistyped field.
Assignment assignment_from_json(const nlohmann::json& body);

nlohmann::json to_json(const ProgressMessage& message);
// Throws std::invalid_argument naming a missing, mistyped or out-of-range field (lines_done must lie
// within 0…lines_total; status is drawing, done, failed or cancelled).
ProgressMessage progress_from_json(const nlohmann::json& body);

}  // namespace aisketch
