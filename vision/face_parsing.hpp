// Face parsing: an indexed mask with the CelebAMask-HQ class numbering, behind an interface that a
// learned parser (BiSeNet and the like) can implement later.
#pragma once

#include <array>
#include <string>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

// CelebAMask-HQ numbering (its g_mask order). "First" parts are on the image's left.
enum FaceClass : uint8_t {
  kBackground = 0,
  kSkin = 1,
  kNose = 2,
  kGlasses = 3,
  kFirstEye = 4,
  kSecondEye = 5,
  kFirstBrow = 6,
  kSecondBrow = 7,
  kFirstEar = 8,
  kSecondEar = 9,
  kMouth = 10,
  kUpperLip = 11,
  kLowerLip = 12,
  kHair = 13,
  kHat = 14,
  kEarring = 15,
  kNecklace = 16,
  kNeck = 17,
  kCloth = 18,
};
constexpr int kFaceClassCount = 19;

const char* face_class_name(int c);

class FaceParser {
 public:
  virtual ~FaceParser() = default;
  // CV_8UC1 of FaceClass values, the size of the aligned BGR photo.
  virtual cv::Mat parse(const cv::Mat& aligned_bgr, const FaceLandmarks& landmarks) const = 0;
};

// One colour per class for people to look at (parsing.png).
cv::Mat colorize_parsing(const cv::Mat& classes);

// 255 where the class is one of the given ones.
cv::Mat class_mask(const cv::Mat& classes, std::initializer_list<int> which);

}  // namespace aisketch
