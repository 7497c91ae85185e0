// A station job's life: synthesizing → ready → queued → drawing → done, failed or cancelled (a job
// may fail or be cancelled from any state before it ends). The names are those of the database, the
// API and the page.
#pragma once

#include <string>
#include <vector>

namespace aisketch {

enum class JobState {
  Synthesizing,  // candidates being made
  Ready,         // candidates shown; a choice may be made
  Queued,        // Draw pressed, waiting for a robot
  Drawing,       // a robot terminal streams it
  Done,
  Failed,
  Cancelled,
};
// The names are those of the database, the API and the page: "synthesizing", "ready", …
std::string to_string(JobState state);
JobState parse_job_state(const std::string& name);  // throws std::invalid_argument naming the states
const std::vector<std::string>& job_state_names();  // in enum order
bool is_final(JobState state);                      // done, failed or cancelled

}  // namespace aisketch
