#include "robot/driver/driver_link.hpp"

#include <chrono>
#include <regex>
#include <stdexcept>

#include "robot/firmware/firmware_vocabulary.hpp"

namespace aisketch {

std::optional<std::string> DriverLink::read_line(double timeout_s) {
  if (!stash.empty()) {
    std::string line = stash.front();
    stash.pop_front();
    return line;
  }
  return port.read_line(timeout_s);
}

std::string DriverLink::command(const std::string& body, double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const int id = ++control_id;
  port.write_line(std::string("#").append(std::to_string(id)).append(" ").append(body));
  const std::string tag = std::string("$").append(std::to_string(id)).append(" ");
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (Clock::now() < deadline) {
    const auto line = port.read_line(0.2);
    if (line && line->rfind(tag, 0) != 0) stash.push_back(*line);
    if (line && line->rfind(tag, 0) == 0) {
      const std::string rest = line->substr(tag.size());
      if (rest.rfind(firmware::kOk, 0) != 0)
        throw std::runtime_error("the arm refused '" + body + "': " + rest + " (" +
                                 firmware::meaning(rest.substr(0, 3)) + ")");
      return rest;
    }
  }
  throw std::runtime_error("no reply from the arm to '" + body + "' within " + std::to_string(int(timeout_s)) + " s");
}

std::optional<Vec3> DriverLink::position(double timeout_s) {
  static const std::regex pos(R"(X(-?[\d.]+) Y(-?[\d.]+) Z(-?[\d.]+))");
  const std::string r = command(firmware::kQueryPosition, timeout_s);
  std::smatch m;
  if (!std::regex_search(r, m, pos)) return std::nullopt;
  return Vec3(std::stod(m[1]), std::stod(m[2]), std::stod(m[3]));
}

}  // namespace aisketch
