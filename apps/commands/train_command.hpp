// `aisketch train --config FILE`: trains the AdaIN sketch decoder or the local eyebrow network.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {
void add_train_command(CLI::App& app, int* exit_code);
}
