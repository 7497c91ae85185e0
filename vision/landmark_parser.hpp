// A face parser: facial parts from the 68 landmarks; the person from a learned segmentation when one
// is given (vision/segmentation/selfie_segmenter.hpp: hair against a dark backdrop included), else
// from GrabCut seeded by a head-and-shoulders prior; hair, neck and clothes from colour models.
#pragma once

#include <memory>

#include "vision/face_parsing.hpp"
#include "vision/segmentation/selfie_segmenter.hpp"

namespace aisketch {

struct LandmarkParserOptions {
  int grabcut_width = 160;  // GrabCut runs on a copy this wide
  int grabcut_iterations = 3;
  double forehead_ratio = 0.55;  // forehead height above the brows, as a share of brows-to-chin
  double skin_distance = 3.0;    // Mahalanobis distance (Lab, lightness down-weighted) still counted as skin
  // The person's silhouette from this network instead of GrabCut (the inner face is the person
  // whatever it says); null: GrabCut.
  std::shared_ptr<const SelfieSegmenter> segmenter;
};

class LandmarkParser : public FaceParser {
 public:
  // Starts filling OpenCV's 8-bit Lab tables on a thread of their own (once a process): the first
  // BGR→Lab conversion builds them, about 0.15 s on one core, which parse() would otherwise pay.
  explicit LandmarkParser(LandmarkParserOptions options = {});
  cv::Mat parse(const cv::Mat& aligned_bgr, const FaceLandmarks& landmarks) const override;

  // 255 on the person (face, hair, neck, clothes), 0 on the background.
  cv::Mat person_mask(const cv::Mat& aligned_bgr, const FaceLandmarks& landmarks) const;

 private:
  LandmarkParserOptions options_;
};

// The face outline: the jaw line closed over an estimated forehead.
std::vector<cv::Point> face_outline(const FaceLandmarks& landmarks, double forehead_ratio);

}  // namespace aisketch
