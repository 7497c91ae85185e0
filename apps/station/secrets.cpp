#include "apps/station/secrets.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/input_error.hpp"

namespace aisketch {

namespace {
constexpr std::size_t kMinTokenChars = 16;
}

std::string random_hex(std::size_t bytes) {
  std::vector<unsigned char> buf(bytes);
  std::size_t got = 0;
  while (got < bytes) {
    const ssize_t n = getrandom(buf.data() + got, bytes - got, 0);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("getrandom failed: ") + std::strerror(errno));
    }
    got += std::size_t(n);
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(2 * bytes);
  for (unsigned char b : buf) {
    out += hex[b >> 4];
    out += hex[b & 15];
  }
  return out;
}

bool constant_time_equal(const std::string& a, const std::string& b) {
  const std::size_t n = std::max(a.size(), b.size());
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned char>(x ^ y);
  }
  return diff == 0;
}

std::string read_token(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read the terminal token file '" + path + "'");
  std::string token;
  std::getline(in, token);
  const auto first = token.find_first_not_of(" \t\r");
  const auto last = token.find_last_not_of(" \t\r");
  token = first == std::string::npos ? "" : token.substr(first, last - first + 1);
  if (token.size() < kMinTokenChars)
    throw InputError("the terminal token in '" + path + "' is shorter than " + std::to_string(kMinTokenChars) +
                     " characters");
  return token;
}

std::string read_or_create_token(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd >= 0) {
    const std::string token = random_hex(32) + "\n";
    const bool ok = ::write(fd, token.data(), token.size()) == ssize_t(token.size());
    ::close(fd);
    if (!ok) throw InputError("cannot write the terminal token file '" + path + "'");
  } else if (errno != EEXIST) {
    throw InputError("cannot create the terminal token file '" + path + "': " + std::strerror(errno));
  }
  return read_token(path);
}

}  // namespace aisketch
