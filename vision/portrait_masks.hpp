// Masks derived from a face parsing: background removal and the compositional sparsity mask M′.
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

// Background pixels become white; the edge is feathered over about a pixel.
cv::Mat remove_background(const cv::Mat& bgr, const cv::Mat& classes);

// How cluttered the background is: the share of its pixels (away from the person's edge) on a Canny
// edge. A plain wall is about 0.01, a street scene 0.1 and more; 0 when no background is left.
double background_clutter(const cv::Mat& bgr, const cv::Mat& classes);

struct SparsityMaskOptions {
  int erosion_px = 5;  // how far the zero areas (facial parts, part boundaries) are enlarged
};

// M′ for the compositional-sparsity loss: 255 on background, skin, hair, neck and clothes, 0 on eyes,
// brows, nose, lips, mouth and on the boundaries between parts, with the zero areas enlarged.
cv::Mat sparsity_mask(const cv::Mat& classes, const SparsityMaskOptions& options = {});

}  // namespace aisketch
