#include "vision/sketch_agreement.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "core/ink_thinning.hpp"

namespace aisketch {

namespace {

cv::Mat ink_of(const cv::Mat& sketch) { return sketch < 128; }

cv::Mat blurred(const cv::Mat& ink) {
  cv::Mat f;
  ink.convertTo(f, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(f, f, {0, 0}, 4.0);
  return f;
}

cv::Matx33d to33(const cv::Matx23d& m) { return {m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), 0, 0, 1}; }

cv::Mat thin(const cv::Mat& ink) { return thin_ink(ink); }

}  // namespace

void centre_line_f(const cv::Mat& ours, const cv::Mat& reference, double tol, double* f, double* precision,
                   double* recall) {
  const double n_ours = cv::countNonZero(ours), n_ref = cv::countNonZero(reference);
  auto near = [&](const cv::Mat& lines, const cv::Mat& target) {
    cv::Mat dist;
    cv::distanceTransform(target == 0, dist, cv::DIST_L2, 3);
    return double(cv::countNonZero((dist <= tol) & (lines != 0)));
  };
  const double p = n_ours > 0 ? near(ours, reference) / n_ours : 0, r = n_ref > 0 ? near(reference, ours) / n_ref : 0;
  *precision = p, *recall = r, *f = p + r > 0 ? 2 * p * r / (p + r) : 0;
}

SketchAgreement compare_sketches(const cv::Mat& ours, const cv::Mat& reference, const std::vector<cv::Matx23d>& guesses,
                                 double tol) {
  CV_Assert(ours.type() == CV_8UC1 && reference.type() == CV_8UC1 && !guesses.empty());
  const cv::Mat ours_ink = ink_of(ours), ref_ink = ink_of(reference);
  const cv::Mat template_img = blurred(ref_ink), input_img = blurred(ours_ink);
  SketchAgreement best;
  best.correlation = -2;
  for (const cv::Matx23d& guess : guesses) {
    // ECC's warp maps template (reference) pixels to input (ours) pixels: the inverse of the guess.
    const cv::Matx33d inv = to33(guess).inv();
    cv::Mat warp = (cv::Mat_<float>(2, 3) << inv(0, 0), inv(0, 1), inv(0, 2), inv(1, 0), inv(1, 1), inv(1, 2));
    double rho = -1;
    try {
      rho = cv::findTransformECC(template_img, input_img, warp, cv::MOTION_AFFINE,
                                 {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 80, 1e-5}, cv::noArray(), 5);
    } catch (const cv::Exception&) {
      warp = (cv::Mat_<float>(2, 3) << inv(0, 0), inv(0, 1), inv(0, 2), inv(1, 0), inv(1, 1),
              inv(1, 2));  // keep the guess
    }
    if (rho > best.correlation || best.correlation == -2) {
      best.correlation = rho;
      cv::Matx33d w(warp.at<float>(0, 0), warp.at<float>(0, 1), warp.at<float>(0, 2), warp.at<float>(1, 0),
                    warp.at<float>(1, 1), warp.at<float>(1, 2), 0, 0, 1);
      const cv::Matx33d fwd = w.inv();
      best.ours_to_reference = cv::Matx23d(fwd(0, 0), fwd(0, 1), fwd(0, 2), fwd(1, 0), fwd(1, 1), fwd(1, 2));
    }
  }
  cv::Mat warped;
  cv::warpAffine(ours_ink, warped, best.ours_to_reference, reference.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  best.ink_ours = cv::countNonZero(warped) / double(reference.total());
  best.ink_reference = cv::countNonZero(ref_ink) / double(reference.total());
  centre_line_f(thin(warped), thin(ref_ink), tol, &best.f, &best.precision, &best.recall);
  return best;
}

}  // namespace aisketch
