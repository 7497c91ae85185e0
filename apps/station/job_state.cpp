#include "apps/station/job_state.hpp"

#include <stdexcept>

namespace aisketch {

const std::vector<std::string>& job_state_names() {
  static const std::vector<std::string> names = {"synthesizing", "ready", "queued", "drawing", "done", "failed", "cancelled"};
  return names;
}

std::string to_string(JobState state) { return job_state_names().at(std::size_t(state)); }

JobState parse_job_state(const std::string& name) {
  const auto& names = job_state_names();
  std::string all;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return JobState(i);
    all += all.empty() ? "" : ", ";
    all += names[i];
  }
  throw std::invalid_argument("job state must be one of " + all + ", not '" + name + "'");
}

bool is_final(JobState s) { return s == JobState::Done || s == JobState::Failed || s == JobState::Cancelled; }

}  // namespace aisketch
