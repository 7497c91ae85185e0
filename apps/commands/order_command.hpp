// `aisketch order IN.svg -o OUT.svg`: reorders the paths of any SVG to cut pen-up time, keeping its units.
#pragma once

#include <CLI/CLI.hpp>

namespace aisketch {

void add_order_command(CLI::App& app, int* exit_code);

}  // namespace aisketch
