// The smoothed structure tensor of a gray picture: per pixel the Gaussian-weighted sums of the
// gradient's products (Sobel, 3×3), whose main eigenvector is the local gradient direction and whose
// normal is the direction of least change. The flow of the classical synthesizer
// (xdog_synthesizer.cpp) and the hair's strands (hair_strands.cpp) both read it. Units: the
// picture's pixels; σ in pixels.
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

struct StructureTensor {
  cv::Mat xx, xy, yy;  // CV_32F: gx², gx·gy, gy², each blurred by σ
};

// `gray` is CV_32F (any range; the tensor scales with its square).
StructureTensor structure_tensor(const cv::Mat& gray, double sigma);

}  // namespace aisketch
