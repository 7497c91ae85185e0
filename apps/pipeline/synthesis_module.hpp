// Finds and loads libaisketch_torch.so, the synthesis networks with libtorch behind them
// (vision/synthesis/synthesis_plugin.hpp), once per process and only when a command needs it. Looked for,
// in order: $AISKETCH_TORCH_MODULE (the file), beside the binary (the build tree), <prefix>/lib/aisketch/
// beside an installed <prefix>/bin/aisketch, then the build tree's apps/ folder.
#pragma once

#include <string>

#include "vision/synthesis/synthesis_plugin.hpp"

namespace aisketch {

// Starts loading it on a background thread and returns at once, so that libtorch's slow start
// overlaps the face detection and parsing that do not need it. Idempotent.
void preload_synthesis_module();

// Waits for it; nullptr when it cannot be loaded, with the reason (the paths tried, dlopen's message) in *why.
const SynthesisPlugin* synthesis_module(std::string* why = nullptr);

}  // namespace aisketch
