// libaisketch_torch.so's entry point: the synthesis library's functions in the plugin table.
#include "vision/synthesis/synthesis_plugin.hpp"

#include "vision/synthesis/brow_synthesizer.hpp"

namespace aisketch {
namespace {

std::unique_ptr<SketchSynthesizer> load_adain(const AdainSynthesizerOptions& options, const std::string& extra_style,
                                              int* extra_index) {
  std::unique_ptr<AdainSynthesizer> s = AdainSynthesizer::load(options);
  if (!extra_style.empty() && extra_index) *extra_index = s->add_style(extra_style);
  return s;
}

std::unique_ptr<BrowSketcher> load_brows(const std::string& path) { return BrowSynthesizer::load(path); }

TrainingOutcome run_train_adain(const AdainTrainingSettings& s, const TrainingProgressFn& progress,
                                const StopFn& stop) {
  return train_adain(s, progress, stop);
}

BrowTrainingOutcome run_train_brows(const BrowTrainingSettings& s, const TrainingProgressFn& progress,
                                    const StopFn& stop) {
  return train_brows(s, progress, stop);
}

const SynthesisPlugin kPlugin{kSynthesisPluginAbi, &load_adain, &load_brows, &run_train_adain, &run_train_brows};

}  // namespace
}  // namespace aisketch

extern "C" __attribute__((visibility("default"))) const aisketch::SynthesisPlugin* aisketch_synthesis_plugin() {
  return &aisketch::kPlugin;
}
