// The table libaisketch_torch.so hands the aisketch binary: everything a command needs from the
// networks, behind virtual interfaces and plain function pointers, so that the binary itself never links
// libtorch and starts in a fraction of the time. Both sides are built from this tree by the same
// compiler; `abi` guards against a stale module from another build.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "vision/brow_sketcher.hpp"
#include "vision/sketch_synthesizer.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"
#include "vision/synthesis/adain_training.hpp"
#include "vision/synthesis/brow_training.hpp"

namespace aisketch {

constexpr int kSynthesisPluginAbi = 1;
constexpr const char* kSynthesisPluginFile = "libaisketch_torch.so";
constexpr const char* kSynthesisPluginEntry = "aisketch_synthesis_plugin";

using TrainingProgressFn = std::function<void(const TrainingProgress&)>;
using StopFn = std::function<bool()>;

struct SynthesisPlugin {
  int abi = kSynthesisPluginAbi;
  // AdainSynthesizer::load, then add_style(extra_style) when it is not empty, its index in *extra_index.
  std::unique_ptr<SketchSynthesizer> (*load_adain)(const AdainSynthesizerOptions& options,
                                                   const std::string& extra_style, int* extra_index) = nullptr;
  std::unique_ptr<BrowSketcher> (*load_brows)(const std::string& model_path) = nullptr;
  TrainingOutcome (*train_adain)(const AdainTrainingSettings&, const TrainingProgressFn&, const StopFn&) = nullptr;
  BrowTrainingOutcome (*train_brows)(const BrowTrainingSettings&, const TrainingProgressFn&, const StopFn&) = nullptr;
};

}  // namespace aisketch

// The module's one exported symbol.
extern "C" const aisketch::SynthesisPlugin* aisketch_synthesis_plugin();
