// What the AdaIN synthesizer reads and how it runs, whichever runtime runs it (OpenCV's dnn module,
// vision/dnn/, for drawing; libtorch, vision/synthesis/, for training and as the reference).
#pragma once

#include <string>
#include <vector>

namespace aisketch {

// AdaIN's σ: the root of the biased variance plus this, per sample and channel, in both runtimes.
inline constexpr double kMomentEps = 1e-5;

struct AdainSynthesizerOptions {
  std::string encoder_path;               // the VGG weights (../shared/models/cd-vgg19-16x/…)
  std::string model_path;                 // decoder + styles (data/models/adain_sketch.safetensors)
  std::vector<std::string> style_images;  // when given, these are the styles instead of the model's
  bool model_styles = true;               // start from the model's styles when no style_images are given
  int threads = 0;                        // libtorch's threads (0: its default); OpenCV's pool is the process's
  // The photo is enlarged by this before synthesis and the sketch brought back to the photo's size.
  // The decoder draws lines of a width of its own in pixels; at 1.5× they are finer against the
  // face's features and outlines no longer come out doubled (benchmarks/results/synthesis).
  double scale = 1.5;
};

}  // namespace aisketch
