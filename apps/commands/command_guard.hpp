// Runs a command body and turns what it throws into one "error:" line and the shared exit codes.
#pragma once

#include <functional>

namespace aisketch {

int run_guarded(const std::function<int()>& body);

}  // namespace aisketch
