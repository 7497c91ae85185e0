#include "apps/pipeline/stroke_ranks.hpp"

#include <opencv2/imgproc.hpp>

#include "planning/stroke_importance.hpp"
#include "vision/face_parsing.hpp"

namespace aisketch {

namespace {

uint8_t rank_of(int face_class) {
  switch (face_class) {
    case kNose:
    case kFirstEye:
    case kSecondEye:
    case kFirstBrow:
    case kSecondBrow:
    case kMouth:
    case kUpperLip:
    case kLowerLip: return uint8_t(StrokeRank::Feature);
    case kSkin:
    case kGlasses: return uint8_t(StrokeRank::Contour);
    case kFirstEar:
    case kSecondEar:
    case kNeck:
    case kHat:
    case kEarring:
    case kNecklace: return uint8_t(StrokeRank::Outline);
    case kHair:
    case kCloth: return uint8_t(StrokeRank::Texture);  // their edge band is raised to Outline below
    case kBackground: return uint8_t(StrokeRank::Background);
    default: return uint8_t(StrokeRank::Unknown);
  }
}

cv::Mat disc(int radius_px) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius_px + 1, 2 * radius_px + 1});
}

}  // namespace

cv::Mat stroke_ranks_from_parsing(const cv::Mat& classes, cv::Size sketch_size, int outline_band_px,
                                  int feature_band_px) {
  if (classes.empty()) return {};
  CV_Assert(classes.type() == CV_8UC1);
  cv::Mat c = classes;
  if (c.size() != sketch_size) cv::resize(classes, c, sketch_size, 0, 0, cv::INTER_NEAREST);
  cv::Mat lut(1, 256, CV_8UC1, cv::Scalar(uint8_t(StrokeRank::Unknown)));
  for (int k = 0; k < kFaceClassCount; ++k) lut.at<uint8_t>(0, k) = rank_of(k);
  cv::Mat ranks;
  cv::LUT(c, lut, ranks);
  const cv::Mat features = ranks == uint8_t(StrokeRank::Feature);  // the parsed features, before any band
  if (outline_band_px > 0) {
    const cv::Mat kernel = disc(outline_band_px);
    for (const int k : {int(kHair), int(kCloth)}) {
      const cv::Mat region = c == k;
      cv::Mat inside;
      cv::erode(region, inside, kernel, {-1, -1}, 1, cv::BORDER_REPLICATE);
      ranks.setTo(uint8_t(StrokeRank::Outline), region & ~inside);
    }
  }
  if (feature_band_px > 0) {
    // An eyelid, a lip line or the nose's wing is drawn on the edge of its parsed region, often just
    // outside it (the parsing and the sketch disagree by a few pixels): features reach that far.
    cv::Mat around;
    cv::dilate(features, around, disc(feature_band_px));
    ranks.setTo(uint8_t(StrokeRank::Feature), around);
  }
  return ranks;
}

}  // namespace aisketch
