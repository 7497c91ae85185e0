#include "robot/driver/uarm_driver.hpp"

#include <chrono>
#include <stdexcept>

#include "robot/driver/driver_link.hpp"
#include "robot/driver/stream_session.hpp"

namespace aisketch {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

struct UarmDriver::Impl : DriverLink {
  using DriverLink::DriverLink;
};

UarmDriver::UarmDriver(const std::string& device, const RobotProfile& profile, DriverOptions options)
    : impl_(std::make_unique<Impl>(device, profile, options)) {}
UarmDriver::~UarmDriver() = default;

void UarmDriver::wait_ready() {
  const auto start = Clock::now();
  const auto deadline = start + std::chrono::duration<double>(impl_->options.ready_timeout_s);
  const auto probe_from = start + std::chrono::duration<double>(impl_->options.ready_probe_after_s);
  while (Clock::now() < deadline) {
    const auto line = impl_->port.read_line(0.2);
    if (line && line->rfind(impl_->options.ready_prefix, 0) == 0) return;
    // A board that was not reset by this open (the port was closed without HUPCL) prints no ready
    // line; one that answers a position query is ready all the same.
    if (!line && Clock::now() >= probe_from) {
      try {
        impl_->command(firmware::kQueryPosition, 1.0);
        return;
      } catch (const PortClosed&) {
        throw;
      } catch (const std::runtime_error&) {
      }
    }
  }
  throw std::runtime_error("no ready line ('" + impl_->options.ready_prefix + "') from the arm on " +
                           impl_->port.device() + " within " + std::to_string(int(impl_->options.ready_timeout_s)) +
                           " s");
}

StreamResult UarmDriver::stream(const GcodeProgram& program, std::size_t from, bool lift_first, StreamControl* control,
                                const std::function<void(const StreamProgress&)>& progress) {
  return StreamSession(*impl_, program, from, control, progress).run(lift_first);
}

std::string UarmDriver::command(const std::string& body, double timeout_s) { return impl_->command(body, timeout_s); }

Vec3 UarmDriver::position() {
  const auto at = impl_->position(5.0);
  if (!at) throw std::runtime_error("the arm answered P2220 without a position");
  return *at;
}

}  // namespace aisketch
