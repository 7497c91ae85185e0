// Eyes as the paper's sketches draw them: an almond outline (a bold upper lid, a fine lower one) with
// the iris filled in. The synthesized sketch draws an eye as nested thin outlines (lids, iris ring,
// highlights), which read as glassy and cost strokes; the paper's artists draw one almond and one
// dark iris. The almond follows the eye's six landmarks (dlib's 36–41 and 42–47) as smooth curves;
// the iris is found in the photo: the darkest disk of the iris's size inside the eye, clipped by the
// lids. An eye that is closed or too small keeps what synthesis drew. Units: aligned-photo pixels.
#pragma once

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

struct PhotoEyeOptions {
  // The almond grown about the eye's centre: the paper's artists draw the lids' outer edge, outside
  // dlib's landmarks (which sit on the lid margins), and eyes a little large.
  double grow_width = 1.0, grow_height = 1.0;
  double iris_radius = 0.21;    // the iris's radius, in eye widths (corner to corner, before growing)
  double upper_lid = 1.0 / 14;  // the upper lid's line width, in eye widths
  double lower_lid = 1.0 / 30;  // the lower lid's
  double clear_rim = 0.14;      // synthesis's ink within this of the eye (eye widths) is cleared first
  double min_width_px = 12.0;   // smaller eyes keep their synthesized drawing
  double min_opening = 0.18;    // an eye open less than this (lid gap over width) counts as closed
};

struct PhotoEye {
  bool drawn = false;
  cv::Point2d iris;  // the filled iris's centre
  double radius = 0;
};

// Draws both eyes (first: landmarks 36–41, second: 42–47) into `sketch` (CV_8UC1, 0 ink, 255 paper,
// the aligned photo's size) from `aligned_bgr`. Returns what was drawn per eye.
std::array<PhotoEye, 2> draw_photo_eyes(cv::Mat& sketch, const cv::Mat& aligned_bgr, const FaceLandmarks& landmarks,
                                        const PhotoEyeOptions& options = {});

}  // namespace aisketch
