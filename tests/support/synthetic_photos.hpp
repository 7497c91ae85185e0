// Face photos the project renders itself (a shaded studio portrait that dlib's detector finds), with the
// ground truth that tests check against: eye centres and the person's silhouette.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace aisketch::testing {

struct SyntheticFace {
  cv::Mat photo;          // BGR 8-bit
  cv::Point2d first_eye;  // pupil centre on the image's left
  cv::Point2d second_eye;
  cv::Mat person;  // 255 on the person (hair, face, neck, shirt), 0 on the backdrop
};

// 512 × 640 at scale 1; `scale` resizes the whole picture, `seed` varies the sensor noise.
SyntheticFace synthetic_face(double scale = 1.0, uint32_t seed = 7);

}  // namespace aisketch::testing
