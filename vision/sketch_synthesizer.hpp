// A sketch synthesizer turns a (background-removed, aligned) photo into a gray line drawing in one of
// its styles. The classical FDoG synthesizer and the AdaIN network both implement it.
#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

class SketchSynthesizer {
 public:
  virtual ~SketchSynthesizer() = default;
  virtual std::string name() const = 0;
  // What runs it: "opencv" (the classical synthesizer), "onednn" (the network, vision/dnn) or "libtorch".
  virtual std::string runtime() const { return "opencv"; }
  virtual int style_count() const = 0;
  virtual std::string style_name(int style) const = 0;
  // BGR 8-bit in; CV_8UC1 out, white paper and dark lines, the same size.
  virtual cv::Mat synthesize(const cv::Mat& bgr, int style) const = 0;
};

}  // namespace aisketch
