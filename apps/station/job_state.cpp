#include "apps/station/job_state.hpp"

#include <stdexcept>

#include "core/named_enum.hpp"

namespace aisketch {

const std::vector<std::string>& job_state_names() {
  static const std::vector<std::string> names = {"synthesizing", "ready",  "queued",   "drawing",
                                                 "done",         "failed", "cancelled"};
  return names;
}

std::string to_string(JobState state) { return job_state_names().at(std::size_t(state)); }

JobState parse_job_state(const std::string& name) {
  return parse_named<JobState>(name, job_state_names(), "job state");
}

bool is_final(JobState s) { return s == JobState::Done || s == JobState::Failed || s == JobState::Cancelled; }

}  // namespace aisketch
