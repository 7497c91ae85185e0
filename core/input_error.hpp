// The error for input a user handed us that cannot be used (bad file, bad values); exit code 2.
#pragma once

#include <stdexcept>

namespace aisketch {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace aisketch
