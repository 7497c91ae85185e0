#include "apps/station/terminal_protocol.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace aisketch {

namespace {

// The field `key` of an object body, of the JSON type `check` accepts; `fallback` when absent (null:
// required).
template <class T, class Check>
T field(const nlohmann::json& body, const char* key, Check check, const char* type,
        const nlohmann::json& fallback = nullptr) {
  if (!body.contains(key)) {
    if (fallback.is_null()) throw std::invalid_argument(std::string("the field '") + key + "' is missing");
    return fallback.get<T>();
  }
  const nlohmann::json& v = body[key];
  if (!check(v)) throw std::invalid_argument(std::string("the field '") + key + "' must be " + type);
  return v.get<T>();
}

const auto is_string = [](const nlohmann::json& v) { return v.is_string(); };
const auto is_count = [](const nlohmann::json& v) { return v.is_number_integer() && v.get<long long>() >= 0; };
const auto is_number = [](const nlohmann::json& v) { return v.is_number(); };
const auto is_bool = [](const nlohmann::json& v) { return v.is_boolean(); };

}  // namespace

nlohmann::json to_json(const Assignment& a) {
  return {
      {"job", a.job}, {"profile", a.profile}, {"gcode", a.gcode}, {"from_line", a.from_line}, {"resumed", a.resumed}};
}

Assignment assignment_from_json(const nlohmann::json& body) {
  if (!body.is_object()) throw std::invalid_argument("an assignment must be a JSON object");
  Assignment a;
  a.job = field<std::string>(body, "job", is_string, "a string");
  if (a.job.empty()) throw std::invalid_argument("the field 'job' is empty");
  a.profile = field<std::string>(body, "profile", is_string, "a string");
  a.gcode = field<std::string>(body, "gcode", is_string, "a string");
  a.from_line = field<int64_t>(body, "from_line", is_count, "a count (an integer ≥ 0)", 0);
  a.resumed = field<bool>(body, "resumed", is_bool, "true or false", false);
  return a;
}

nlohmann::json to_json(const ProgressMessage& m) {
  const ProgressReport& p = m.report;
  return {{"job", m.job},     {"lines_done", p.lines_done},    {"lines_total", p.lines_total},
          {"eta_s", p.eta_s}, {"status", to_string(p.status)}, {"error", p.error}};
}

ProgressMessage progress_from_json(const nlohmann::json& body) {
  if (!body.is_object() || !body.contains("job") || !body["job"].is_string())
    throw std::invalid_argument("send {\"job\": ID, \"lines_done\": N, ...}");
  ProgressMessage m;
  m.job = body["job"].get<std::string>();
  ProgressReport& p = m.report;
  p.lines_done = field<int64_t>(body, "lines_done", is_count, "a count (an integer ≥ 0)", 0);
  p.lines_total = field<int64_t>(body, "lines_total", is_count, "a count (an integer ≥ 0)", 0);
  p.eta_s = field<double>(body, "eta_s", is_number, "a number", 0.0);
  const std::string status = field<std::string>(body, "status", is_string, "a string", to_string(JobState::Drawing));
  try {
    p.status = parse_job_state(status);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("the field 'status' must be drawing, done, failed or cancelled, not '" + status + "'");
  }
  if (p.status != JobState::Drawing && !is_final(p.status))
    throw std::invalid_argument("the field 'status' must be drawing, done, failed or cancelled, not '" + status + "'");
  p.error = field<std::string>(body, "error", is_string, "a string", "");
  if (p.lines_done > p.lines_total) throw std::invalid_argument("lines_done must be within 0…lines_total");
  return m;
}

}  // namespace aisketch
