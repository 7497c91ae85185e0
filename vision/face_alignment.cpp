#include "vision/face_alignment.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace aisketch {

cv::Size aligned_size(cv::Size source, const AlignmentSpec& spec) {
  const double aspect = source.width > 0 ? double(source.height) / source.width : 1.0;
  return aspect >= spec.portrait_from_aspect ? spec.portrait : spec.square;
}

cv::Matx23d eye_similarity(cv::Point2d first, cv::Point2d second, cv::Point2d first_target, cv::Point2d second_target) {
  const cv::Point2d d = second - first, t = second_target - first_target;
  const double len = std::hypot(d.x, d.y);
  const double scale = len > 1e-9 ? std::hypot(t.x, t.y) / len : 1.0;
  const double angle = std::atan2(t.y, t.x) - std::atan2(d.y, d.x);
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  // [c −s; s c]·first + offset = first_target
  return {c, -s, first_target.x - (c * first.x - s * first.y), s, c, first_target.y - (s * first.x + c * first.y)};
}

AlignedFace align_face(const cv::Mat& bgr, const FaceLandmarks& landmarks, const AlignmentSpec& spec) {
  AlignedFace out;
  const cv::Size size = aligned_size(bgr.size(), spec);
  out.transform = eye_similarity(locate_pupil(bgr, landmarks, 36), locate_pupil(bgr, landmarks, 42), spec.first_eye,
                                 spec.second_eye);
  const double scale = std::hypot(out.transform(0, 0), out.transform(1, 0));

  // Large reductions go through an area-averaged copy first so the crop does not alias.
  cv::Mat source = bgr;
  cv::Matx23d m = out.transform;
  if (scale < 0.5) {
    const double pre = scale * 1.5;
    cv::resize(bgr, source, {}, pre, pre, cv::INTER_AREA);
    const double sx = double(source.cols) / bgr.cols, sy = double(source.rows) / bgr.rows;
    for (int r = 0; r < 2; ++r) {
      m(r, 0) /= sx;
      m(r, 1) /= sy;
    }
  }
  cv::warpAffine(source, out.image, cv::Mat(m), size, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat inside;
  cv::warpAffine(cv::Mat(source.size(), CV_8UC1, cv::Scalar(255)), inside, cv::Mat(m), size, cv::INTER_LINEAR,
                 cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Mat outside = inside < 128;
  if (cv::countNonZero(outside) > 0) {
    out.outside = outside;
    if (spec.outside_blur_px > 0) {
      cv::Mat blurred;
      cv::GaussianBlur(out.image, blurred, {0, 0}, spec.outside_blur_px);
      blurred.copyTo(out.image, outside);
    }
  }
  out.landmarks = landmarks.transformed(out.transform);
  return out;
}

}  // namespace aisketch
