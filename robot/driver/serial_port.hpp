// A serial line (termios, 115200 8N1 raw) or any tty such as the emulator's pseudo-terminal: write
// lines, read lines with a timeout, and tell a vanished port from silence.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace aisketch {

class PortClosed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SerialPort {
 public:
  // Throws std::runtime_error naming the device when it cannot be opened or configured.
  explicit SerialPort(const std::string& device, int baud = 115200);
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;
  ~SerialPort();

  void write_line(const std::string& line);  // appends "\n"; throws PortClosed
  // The next complete line (without "\r\n"), or nothing after timeout_s; throws PortClosed.
  std::optional<std::string> read_line(double timeout_s);
  const std::string& device() const { return device_; }

 private:
  int fd_ = -1;
  std::string device_, buffer_;
};

}  // namespace aisketch
