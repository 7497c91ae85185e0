// How well one line sketch agrees with another of the same face drawn in another frame: an affine
// registration (ECC on blurred ink, from the given starting guesses, the best correlation kept), then
// the F-score of the two centre lines at a pixel tolerance.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

struct SketchAgreement {
  double f = 0, precision = 0, recall = 0;
  double correlation = 0;                  // ECC's, of the kept registration (−1 when none converged)
  double ink_ours = 0, ink_reference = 0;  // ink fraction of each, in the reference frame
  cv::Matx23d ours_to_reference;
};

// ours, reference: CV_8UC1, 0 ink and 255 paper. guesses: maps from our pixels to the reference's.
SketchAgreement compare_sketches(const cv::Mat& ours, const cv::Mat& reference, const std::vector<cv::Matx23d>& guesses,
                                 double tolerance_px = 3.0);

// The F-score of two centre-line images of the same size (non-zero = line) at a tolerance.
void centre_line_f(const cv::Mat& ours, const cv::Mat& reference, double tolerance_px, double* f, double* precision,
                   double* recall);

}  // namespace aisketch
