// The photo → sketch stage as the commands use it: flags, building the pipeline, and the files and
// report section it produces (aligned.png, parsing.png, sparsity_mask.png, sketch_N.png).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/pipeline/output_dir.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"

namespace aisketch {

// --synth: which synthesizer draws the sketch.
enum class SynthChoice { Auto, Adain, Xdog };
const std::vector<std::string>& synth_choice_names();   // in enum order: auto, adain, xdog
SynthChoice parse_synth_flag(const std::string& name);  // InputError naming the choices

// --synthesis-runtime: what runs the adain network. onednn (vision/dnn on oneDNN, no libtorch: the fast
// cold start) or libtorch (the training runtime, the reference). Same weights, the same sketch within
// rounding (tests/dnn_synthesis_test.cpp). The eyebrow network (--brows-from network) needs libtorch.
enum class SynthesisRuntime { Onednn, Libtorch };
const std::vector<std::string>& synthesis_runtime_names();          // in enum order: onednn, libtorch
SynthesisRuntime parse_synthesis_runtime(const std::string& name);  // InputError naming the choices

struct PortraitFlags {
  int alternatives = 1;
  std::string synth = "auto";  // adain when its weights and encoder are found, else xdog (with one warning)
  std::string synthesis_runtime = "onednn";  // what runs adain: onednn or libtorch
  std::string landmarks_model = FaceDetectorOptions{}.shape_predictor_path;
  double sketch_threshold = PortraitOptions{}.threshold;
  int texture_dash_px = PortraitOptions{}.texture_dash_px;  // 0 keeps the dashes of hair and clothes texture
  int skin_dash_px = PortraitOptions{}.skin_dash_px;        // 0 keeps the dots and dashes on the skin
  std::string background = "auto";                          // keep, remove, or auto (remove only a cluttered one)
  std::string segmentation = "learned";                     // the person's silhouette: learned or grabcut
  double synth_scale = AdainSynthesizerOptions{}.scale;     // adain: the photo enlarged by this for synthesis
  std::string hair_style;             // a style number (1-based) or a sketch image; empty: no style fusion
  std::vector<std::string> styles;    // sketch images to use as the styles (adain)
  std::string encoder, model, brows;  // weights; empty: the defaults (see model_paths.hpp)
  std::string brows_from = to_string(kDefaultBrowSource);   // photo, network or global
  bool local_brows = true;                                  // false: global brows whatever brows_from says
  std::string eyes_from = to_string(kDefaultEyeSource);     // network or photo
  std::string mouth_from = to_string(kDefaultMouthSource);  // network or line
  std::string hair_from = to_string(kDefaultHairSource);    // network, strands or traced
};

void add_portrait_flags(CLI::App* cmd, PortraitFlags& flags);
std::unique_ptr<PortraitPipeline> make_portrait_pipeline(const PortraitFlags& flags);
// The default pipeline, built on first use and kept for the process (each bench or batch worker).
const PortraitPipeline& default_portrait_pipeline();

// Stages the files; returns their names.
std::vector<std::string> write_portrait_files(OutputDir& out, const PortraitResult& result);
// The same in two steps: the files encoded (name, PNG bytes; any thread), then staged in `out`.
std::vector<std::pair<std::string, std::string>> portrait_files(const PortraitResult& result);
std::vector<std::string> write_portrait_files(OutputDir& out,
                                              const std::vector<std::pair<std::string, std::string>>& files);
nlohmann::json portrait_report(const std::string& photo, const PortraitPipeline& pipeline,
                               const PortraitResult& result);

}  // namespace aisketch
