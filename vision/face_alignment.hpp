// Similarity alignment of a face: the pupils (locate_pupil) go to fixed positions, then a 512 × 512 (1:1) or
// 512 × 680 (3:4) crop chosen from the source's aspect ratio, as in the paper.
#pragma once

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

struct AlignmentSpec {
  cv::Size square{512, 512};
  cv::Size portrait{512, 680};
  double portrait_from_aspect = 1.16;  // height / width at or above which the 3:4 crop is used
  // Where the eye centres land in either crop (the APDrawing / AiSketcher convention).
  cv::Point2d first_eye{198.0, 247.0};
  cv::Point2d second_eye{314.0, 247.0};
  // Where the crop lies beyond the source photo, the repeated border is blurred by this σ (px; 0: not
  // at all), so that its detail is not repeated as streaks for the network to draw.
  double outside_blur_px = 12.0;
};

struct AlignedFace {
  cv::Mat image;            // BGR, the chosen crop size
  cv::Mat outside;          // CV_8UC1, 255 where the crop lies beyond the source photo; empty when nowhere
  cv::Matx23d transform;    // source pixel → aligned pixel
  FaceLandmarks landmarks;  // in the aligned frame
};

cv::Size aligned_size(cv::Size source, const AlignmentSpec& spec);

// The similarity (rotation, uniform scale, translation) taking the two eye centres to the targets.
cv::Matx23d eye_similarity(cv::Point2d first, cv::Point2d second, cv::Point2d first_target, cv::Point2d second_target);

// Pixels outside the source repeat its border (blurred: spec.outside_blur_px), so the background model
// of the parser sees no frame.
AlignedFace align_face(const cv::Mat& bgr, const FaceLandmarks& landmarks, const AlignmentSpec& spec = {});

}  // namespace aisketch
