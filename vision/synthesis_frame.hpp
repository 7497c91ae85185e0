// The frame the AdaIN network draws in, whichever runtime runs it: the photo enlarged by the
// synthesis scale, padded to a multiple of 8 by repeating its edge (the network halves the size three
// times), and the network's gray sketch cropped back and resized to the photo's size. Both
// synthesizers (vision/dnn/dnn_adain_synthesizer, vision/synthesis/adain_synthesizer) go through here.
#pragma once

#include <functional>

#include <opencv2/core.hpp>

namespace aisketch {

// Throws InputError unless 0.25 ≤ scale ≤ 4.
void check_synthesis_scale(double scale);

// bgr: CV_8UC3. run: the padded network input (8-bit BGR) → the network's CV_8UC1 sketch of the same
// size. Returns the sketch at the photo's size.
cv::Mat synthesize_in_frame(const cv::Mat& bgr, double scale, const std::function<cv::Mat(const cv::Mat&)>& run);

}  // namespace aisketch
