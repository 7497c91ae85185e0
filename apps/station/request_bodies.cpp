#include "apps/station/request_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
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

double time_budget_from_field(const std::string& text) {
  const auto refuse = [&] {
    std::ostringstream m;
    m << "time_budget must be 'full', 0 (full detail) or seconds on the arm from " << kMinTimeBudgetS << " to "
      << kMaxTimeBudgetS << ", not '" << text.substr(0, 20) << "'";
    return std::invalid_argument(m.str());
  };
  if (text == "full") return 0.0;
  // Plain decimals only: digits with at most one point (strtod alone would take " 45", hex and exponents).
  if (text.empty() || text.size() > 16 || text.find_first_not_of("0123456789.") != std::string::npos ||
      std::count(text.begin(), text.end(), '.') > 1 || text.front() == '.' || text.back() == '.')
    throw refuse();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) throw refuse();
  if (v == 0) return 0.0;
  if (v < kMinTimeBudgetS || v > kMaxTimeBudgetS) throw refuse();
  return v;
}

std::pair<std::string, ProgressReport> progress_from_body(const std::string& body) {
  ProgressMessage m = progress_from_json(nlohmann::json::parse(body, nullptr, false));
  return {std::move(m.job), m.report};
}

}  // namespace aisketch
