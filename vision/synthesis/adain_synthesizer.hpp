// The paper's neural synthesizer: the fixed VGG encoder, AdaIN towards a style's relu4_1 moments, and
// the trained decoder. Styles are the ones the model file carries, or any sketch image given.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

struct AdainSynthesizerOptions {
  std::string encoder_path;               // the VGG weights (../shared/models/cd-vgg19-16x/…)
  std::string model_path;                 // decoder + styles (data/models/adain_sketch.safetensors)
  std::vector<std::string> style_images;  // when given, these are the styles instead of the model's
  bool model_styles = true;               // start from the model's styles when no style_images are given
  int threads = 0;                        // 0: libtorch's default
  // The photo is enlarged by this before synthesis and the sketch brought back to the photo's size.
  // The decoder draws lines of a width of its own in pixels; at 1.5× they are finer against the
  // face's features and outlines no longer come out doubled (benchmarks/results/synthesis).
  double scale = 1.5;
};

class AdainSynthesizer : public SketchSynthesizer {
 public:
  // Throws std::runtime_error (weights) or InputError (style images) naming the file and the problem.
  static std::unique_ptr<AdainSynthesizer> load(const AdainSynthesizerOptions& options);
  ~AdainSynthesizer() override;

  std::string name() const override { return "adain"; }
  int style_count() const override;
  std::string style_name(int style) const override;
  cv::Mat synthesize(const cv::Mat& bgr, int style) const override;
  // Adds a style from a sketch image (or the average of several); returns its index.
  int add_style(const std::string& image_path);
  int add_style(const std::string& name, const std::vector<std::string>& sketches);

 private:
  struct Impl;
  explicit AdainSynthesizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
