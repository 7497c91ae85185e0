// Closes the face outline the synthesized sketch leaves open (issue 38, part 4). The jaw's landmarks
// (0–16) say where the outline must be; the photo's edges say exactly where: the landmark polyline is
// resampled, each sample may move along its normal, and a Viterbi pass picks the offsets that follow
// the strongest edge while staying smooth (an active contour solved exactly on a band). Where no ink
// of the sketch lies near that contour, and the parsing does not put hair there, the outline is drawn
// in. Pixels are the aligned frame's; the sketch is CV_8UC1, 0 ink and 255 paper.
//
// Not on by default (PortraitOptions::close_face_outline): measured on the validation photos
// (bench_synthesis --full-option close-outline=1) it raised the outline's recall but lowered its F,
// since most of what it draws lies where the paper's sketch has no line within the 3 px tolerance.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "vision/face_landmarks.hpp"

namespace aisketch {

struct OutlineOptions {
  double step_px = 3.0;         // spacing of the contour's samples
  double search_share = 0.05;   // how far a sample may move along its normal, as a share of the face width
  double prior_weight = 0.3;    // pull towards the landmarks (per squared share of the search band)
  double smooth_weight = 0.08;  // cost of a one-pixel change of offset between neighbouring samples
  double covered_px = 5.0;      // a sample with ink this near is already drawn
  int min_gap_samples = 3;      // shorter runs of uncovered samples are left open
  int first_landmark = 1;       // the span closed: landmarks first..last of the jaw (0–16)
  int last_landmark = 15;
  double thickness_share = 0.006;  // line width drawn, as a share of the frame's width (3 px at 512)
};

// The jaw contour from landmark first to last, snapped to the photo's edges (aligned-frame pixels,
// one point per step_px along the landmark polyline).
std::vector<cv::Point2d> snapped_jaw(const cv::Mat& aligned_bgr, const FaceLandmarks& landmarks,
                                     const OutlineOptions& options = {});

struct OutlineClosing {
  int gaps = 0;              // runs of the contour drawn in
  double drawn_px = 0;       // their length
  double covered_share = 0;  // share of the contour's samples the sketch had drawn already
};

// Draws the open parts of the snapped jaw contour into `sketch`; `classes` (FaceClass per pixel, may
// be empty) keeps it off the hair.
OutlineClosing close_face_outline(cv::Mat& sketch, const cv::Mat& aligned_bgr, const cv::Mat& classes,
                                  const FaceLandmarks& landmarks, const OutlineOptions& options = {});

}  // namespace aisketch
