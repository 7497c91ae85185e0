#include "apps/station/request_bodies.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace aisketch {

int choice_from_body(const std::string& body, const std::string& form_value) {
  if (!form_value.empty()) {
    if (form_value.size() > 3 || form_value.find_first_not_of("0123456789") != std::string::npos)
      throw std::invalid_argument("candidate must be the portrait's number, not '" + form_value.substr(0, 20) + "'");
    return std::stoi(form_value);
  }
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_object() && j.contains("candidate") && j["candidate"].is_number_integer()) {
    const auto k = j["candidate"].get<long long>();
    if (k >= 0 && k <= 999) return int(k);
  }
  throw std::invalid_argument("send {\"candidate\": N} with N the portrait's number");
}

std::pair<std::string, ProgressReport> progress_from_body(const std::string& body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("job") || !j["job"].is_string()) throw std::invalid_argument("send {\"job\": ID, \"lines_done\": N, ...}");
  ProgressReport p;
  try {
    p.lines_done = j.value("lines_done", int64_t(0));
    p.lines_total = j.value("lines_total", int64_t(0));
    p.eta_s = j.value("eta_s", 0.0);
    p.status = j.value("status", std::string(job_state::drawing));
    p.error = j.value("error", std::string());
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("a progress field has the wrong type: ") + e.what());
  }
  if (p.lines_done < 0 || p.lines_total < 0 || p.lines_done > p.lines_total) throw std::invalid_argument("lines_done must be within 0…lines_total");
  return {j["job"].get<std::string>(), p};
}

}  // namespace aisketch
