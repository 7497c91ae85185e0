// The driver's side of the serial line to the arm: the port, the robot it drives, and control
// commands (numbered from 900000, apart from a drawing's lines) that wait for their own reply while
// every other line read meanwhile is kept, in order, for the stream.
#pragma once

#include <deque>
#include <optional>
#include <string>

#include "kinematics/robot_profile.hpp"
#include "robot/driver/serial_port.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch {

struct DriverLink {
  DriverLink(const std::string& device, const RobotProfile& p, DriverOptions o)
      : port(device), profile(p), options(std::move(o)) {}

  SerialPort port;
  RobotProfile profile;
  DriverOptions options;
  int control_id = 900000;
  std::deque<std::string> stash;  // lines read while waiting for a control reply, for the stream

  // A kept line first, else the port's next line; nothing after timeout_s. Throws PortClosed.
  std::optional<std::string> read_line(double timeout_s);
  // Sends one control command and returns its reply after "$n " ("ok …"); throws std::runtime_error
  // when the arm refuses it or does not answer within timeout_s, PortClosed when the port vanishes.
  std::string command(const std::string& body, double timeout_s);
  // P2220: where the joint encoders put the tool (robot frame, mm); nullopt when the reply holds no
  // position. Throws as command() does.
  std::optional<Vec3> position(double timeout_s);
};

}  // namespace aisketch
