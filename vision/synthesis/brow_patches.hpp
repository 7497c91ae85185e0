// Where a brow patch is cut: a square around landmarks 17–21 (first brow) or 22–26 (second), 1.2×
// the brow's width, used alike for training pairs and for synthesis so the two see the same framing.
#pragma once

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

cv::Rect brow_box(const FaceLandmarks& landmarks, int brow /* 0 first, 1 second */);
// The gray patch of `image` in box (white outside the image), resized to side × side.
cv::Mat cut_patch(const cv::Mat& image, const cv::Rect& box, int side);
// Gray patch normalized to zero mean, unit deviation, clipped to ±3 and mapped to [−1, 1]: photos of
// any exposure look alike to the network.
cv::Mat normalize_photo_patch(const cv::Mat& gray_patch);

}  // namespace aisketch
