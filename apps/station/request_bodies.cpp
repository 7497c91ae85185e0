#include "apps/station/request_bodies.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "apps/station/terminal_protocol.hpp"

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
  ProgressMessage m = progress_from_json(nlohmann::json::parse(body, nullptr, false));
  return {std::move(m.job), m.report};
}

}  // namespace aisketch
