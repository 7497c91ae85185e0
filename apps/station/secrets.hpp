// The station's secrets: random bytes from the operating system's cryptographic generator
// (getrandom(2)) for job ids and terminal tokens, a comparison whose time does not depend on where two
// strings differ, and the terminal token file that `serve` creates (mode 0600) or reads.
#pragma once

#include <cstddef>
#include <string>

namespace aisketch {

// 2·bytes lowercase hex digits; throws std::runtime_error when the generator fails.
std::string random_hex(std::size_t bytes);

// True when a and b are equal; its time depends on their lengths only.
bool constant_time_equal(const std::string& a, const std::string& b);

// The token in `path` (its first line, trimmed), creating the file with a new 256-bit token, readable
// by its owner only, when it does not exist. Throws InputError when it cannot be read or written, or
// holds fewer than 16 characters.
std::string read_or_create_token(const std::string& path);

// The token in `path`; throws InputError naming the file when it is missing or too short.
std::string read_token(const std::string& path);

}  // namespace aisketch
