// The paper's neural synthesizer: the fixed VGG encoder, AdaIN towards a style's relu4_1 moments, and
// the trained decoder. Styles are the ones the model file carries, or any sketch image given.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vision/adain_options.hpp"
#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

class AdainSynthesizer : public SketchSynthesizer {
 public:
  // Throws std::runtime_error (weights) or InputError (style images) naming the file and the problem.
  static std::unique_ptr<AdainSynthesizer> load(const AdainSynthesizerOptions& options);
  ~AdainSynthesizer() override;

  std::string name() const override { return "adain"; }
  std::string runtime() const override { return "libtorch"; }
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
