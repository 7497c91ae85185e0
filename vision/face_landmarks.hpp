// Face detection and the 68 landmarks (dlib's HOG detector and shape predictor). The largest face wins.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

// The iBUG 300-W 68-point layout: jaw 0–16, brows 17–21 and 22–26, nose 27–35, eyes 36–41 and 42–47,
// outer lips 48–59, inner lips 60–67. "First" means the one on the image's left.
struct FaceLandmarks {
  cv::Rect2d box;
  std::array<cv::Point2d, 68> points;

  cv::Point2d first_eye() const;   // mean of the eye contour 36–41
  cv::Point2d second_eye() const;  // mean of 42–47
  // Maps every point and the box through a 2×3 affine transform.
  FaceLandmarks transformed(const cv::Matx23d& m) const;
};

struct FaceDetectorOptions {
  std::string shape_predictor_path = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  int min_face_px = 64;         // smaller faces count as no face (the universal path)
  int detect_max_side = 800;    // the detector runs on a copy at most this large
  std::string model_cache_dir;  // where the fast-loading copies of dlib's models go (dlib_model_cache.hpp); empty: none
};

class FaceLandmarker {
 public:
  // Starts loading the detector and the shape predictor in the background; throws InputError when the
  // predictor's file is missing.
  explicit FaceLandmarker(FaceDetectorOptions options = {});
  FaceLandmarker(FaceLandmarker&&) noexcept;
  FaceLandmarker& operator=(FaceLandmarker&&) noexcept;
  ~FaceLandmarker();

  // The largest face of at least min_face_px, in the coordinates of the given BGR or gray image.
  std::optional<FaceLandmarks> detect(const cv::Mat& image) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch

namespace aisketch {

// The pupil of one eye (first = 36 or 42): across, the contour mean; up and down, the centroid of the
// darkest quarter of the eye opening, since the contour mean sits below the pupil on most faces.
// Falls back to the contour mean for a closed or unreadable eye.
cv::Point2d locate_pupil(const cv::Mat& image, const FaceLandmarks& landmarks, int first);

}  // namespace aisketch
