// The paper's AdaIN synthesizer run on oneDNN (vision/dnn/conv_chain): the same encoder, AdaIN and decoder, read
// from the same files, as vision/synthesis/adain_synthesizer (libtorch), which stays the reference and
// the trainer. Drawing uses this one: it needs no libtorch, so a cold `draw` does not pay libtorch's
// start (tests/dnn_synthesis_test.cpp holds the two runtimes to the same sketch).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/adain_options.hpp"
#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

class DnnAdainSynthesizer : public SketchSynthesizer {
 public:
  // Throws std::runtime_error (unreadable weights) or InputError (not these networks; style images),
  // naming the file and the problem. options.threads is libtorch's and is not used here.
  static std::unique_ptr<DnnAdainSynthesizer> load(const AdainSynthesizerOptions& options);
  ~DnnAdainSynthesizer() override;

  std::string name() const override { return "adain"; }
  std::string runtime() const override { return "onednn"; }
  int style_count() const override;
  std::string style_name(int style) const override;
  cv::Mat synthesize(const cv::Mat& bgr, int style) const override;
  // Adds a style from sketch images (their moments averaged); returns its index.
  int add_style(const std::string& name, const std::vector<std::string>& sketches);
  int add_style(const std::string& image_path);

  // The encoder's relu4_1 of an 8-bit gray or BGR image (RGB in [0, 1] as the network was trained):
  // a 1×C×H/8×W/8 float blob. For tests and the style moments.
  cv::Mat relu4_1(const cv::Mat& image) const;
  // The decoder's picture of relu4_1 features (1×C×h×w): 1×3×8h×8w float, about [0, 1].
  cv::Mat decode(const cv::Mat& features) const;

 private:
  struct Impl;
  explicit DnnAdainSynthesizer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Per-channel AdaIN of a 1×C×H×W float blob towards a style's moments (biased variance + 1e-5 under the
// root, as vision/synthesis/adain.hpp): t = σ_s·(x − μ(x))/σ(x) + μ_s. Computed in double, stored float.
cv::Mat adain_blob(const cv::Mat& content, const std::vector<float>& style_mean, const std::vector<float>& style_std);

}  // namespace aisketch
