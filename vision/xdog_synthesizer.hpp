// The classical synthesizer (--synth xdog): a flow-guided difference of Gaussians (Kang et al. 2007,
// with Winnemöller's soft threshold), tuned for sparse, continuous brush lines on portraits.
#pragma once

#include <vector>

#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

struct XdogStyle {
  std::string name;
  double sigma_c = 1.0;       // line scale (px at 512 px width)
  double k = 1.6;             // surround / centre scale ratio
  double tau = 0.99;          // surround weight
  double sigma_m = 3.0;       // smoothing along the edge flow (px)
  double tensor_sigma = 3.0;  // smoothing of the structure tensor that gives the flow
  double threshold = 0.02;    // edge response (of a 0…1 image) above which a pixel is ink
  double phi = 60.0;          // steepness of the soft threshold
  double dark_fill = 0.0;     // luminance below which dark areas are filled (0: none)
  int min_area_px = 12;       // specks below this are dropped
  double clahe_clip = 2.0;    // local contrast equalization before the DoG (0: off)
};

class XdogSynthesizer : public SketchSynthesizer {
 public:
  XdogSynthesizer();
  explicit XdogSynthesizer(std::vector<XdogStyle> styles) : styles_(std::move(styles)) {}
  std::string name() const override { return "xdog"; }
  int style_count() const override { return int(styles_.size()); }
  std::string style_name(int style) const override;
  cv::Mat synthesize(const cv::Mat& bgr, int style) const override;

 private:
  std::vector<XdogStyle> styles_;
};

}  // namespace aisketch
