#include "robot/driver/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <chrono>
#include <cstring>

namespace aisketch {

SerialPort::SerialPort(const std::string& device, int baud) : device_(device) {
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
  if (fd_ < 0) throw std::runtime_error("cannot open serial port '" + device + "': " + std::strerror(errno));
  termios tio{};
  if (tcgetattr(fd_, &tio) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("'" + device + "' is not a serial port: " + why);
  }
  cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD | CS8;
  tio.c_cflag &= ~tcflag_t(PARENB | CSTOPB);
  // Opening the port raises DTR, and the board's auto-reset circuit reboots it: its motors let go for
  // a moment and a raised arm drops. That first open cannot be helped; without HUPCL, closing the port
  // leaves DTR up, so the next open (a reconnect, `send` after `calibrate`) does not reset the board.
  tio.c_cflag &= ~tcflag_t(HUPCL);
  const speed_t speed = baud == 115200 ? B115200 : baud == 9600 ? B9600 : B115200;
  cfsetispeed(&tio, speed);
  cfsetospeed(&tio, speed);
  tcsetattr(fd_, TCSANOW, &tio);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write_line(const std::string& line) {
  const std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n > 0) {
      done += std::size_t(n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      pollfd p{fd_, POLLOUT, 0};
      ::poll(&p, 1, 100);
      continue;
    }
    throw PortClosed("the serial port '" + device_ + "' went away while writing");
  }
}

std::optional<std::string> SerialPort::read_line(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const auto nl = buffer_.find('\n');
    if (nl != std::string::npos) {
      std::string line = buffer_.substr(0, nl);
      buffer_.erase(0, nl + 1);
      while (!line.empty() && (line.back() == '\r' || line.back() == '\0')) line.pop_back();
      return line;
    }
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return std::nullopt;
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, int(std::ceil(left * 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) continue;
    if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) {
      if (!(p.revents & POLLIN)) throw PortClosed("the serial port '" + device_ + "' was disconnected");
    }
    char chunk[512];
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n > 0)
      buffer_.append(chunk, std::size_t(n));
    else if (n == 0 || (errno != EAGAIN && errno != EINTR))
      throw PortClosed("the serial port '" + device_ + "' was disconnected");
  }
}

}  // namespace aisketch
