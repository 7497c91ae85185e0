#include "vision/sketch_parts.hpp"

#include <algorithm>
#include <functional>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/ink_thinning.hpp"
#include "vision/face_parsing.hpp"

namespace aisketch {

namespace {

cv::Mat any_of(const cv::Mat& classes, std::initializer_list<int> ids) {
  cv::Mat m = cv::Mat::zeros(classes.size(), CV_8UC1);
  for (int id : ids) m |= classes == id;
  return m;
}

cv::Mat grown(const cv::Mat& mask, int px) {
  if (px <= 0) return mask.clone();
  cv::Mat out;
  cv::dilate(mask, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * px + 1, 2 * px + 1}));
  return out;
}

// Pixels within px of the mask's edge, on either side.
cv::Mat edge_band(const cv::Mat& mask, int px) {
  cv::Mat inside, outside;
  cv::distanceTransform(mask, inside, cv::DIST_L2, 3);
  cv::distanceTransform(~mask, outside, cv::DIST_L2, 3);
  return (mask & (inside <= px)) | (~mask & (outside <= px));
}

struct PieceLengths {
  double short_share = -1;     // of the length, in pieces shorter than short_mm
  double half_length_mm = -1;  // half the length lies in pieces at least this long
};

// The 8-connected pieces of centre line that lie mostly in `region`: the share of their length in
// pieces shorter than short_mm, and the length-weighted median piece; −1 when no piece lies there.
PieceLengths piece_lengths(const cv::Mat& lines, const cv::Mat& region, double mm_per_px, double short_mm) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(lines, labels, stats, centroids, 8, CV_32S);
  std::vector<int> inside(std::size_t(std::max(n, 1)), 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0 && region.at<uint8_t>(y, x)) ++inside[std::size_t(l)];
    }
  double all = 0, short_len = 0;
  std::vector<double> pieces;
  for (int l = 1; l < n; ++l) {
    const int px = stats.at<int>(l, cv::CC_STAT_AREA);
    if (2 * inside[std::size_t(l)] <= px) continue;
    const double mm = px * mm_per_px;
    pieces.push_back(mm);
    all += mm;
    if (mm < short_mm) short_len += mm;
  }
  PieceLengths out;
  if (all <= 0) return out;
  out.short_share = short_len / all;
  std::sort(pieces.begin(), pieces.end(), std::greater<>());
  double acc = 0;
  for (double mm : pieces) {
    acc += mm;
    if (acc >= 0.5 * all) {
      out.half_length_mm = mm;
      break;
    }
  }
  return out;
}

const cv::Vec3b kTint[kSketchPartCount] = {
    {205, 235, 205},  // brows
    {235, 215, 195},  // eyes
    {215, 235, 235},  // nose
    {215, 205, 240},  // mouth
    {190, 240, 250},  // face outline
    {240, 225, 235},  // ears
    {200, 220, 235},  // hair
    {235, 235, 215},  // neck and clothes
    {240, 248, 250},  // inner face
    {255, 255, 255},  // background
};

}  // namespace

const char* sketch_part_name(SketchPart p) {
  static const char* names[kSketchPartCount] = {"brows", "eyes", "nose",         "mouth",      "face_outline",
                                                "ears",  "hair", "neck_clothes", "inner_face", "background"};
  return names[int(p)];
}

const char* frame_band_name(FrameBand b) {
  static const char* names[kFrameBandCount] = {"top", "middle", "bottom"};
  return names[int(b)];
}

cv::Mat part_regions(const cv::Mat& parsed, cv::Size size) {
  cv::Mat regions(size, CV_8UC1, cv::Scalar(int(SketchPart::Background)));
  if (parsed.empty()) return regions;
  cv::Mat classes = parsed;
  if (classes.size() != size) cv::resize(parsed, classes, size, 0, 0, cv::INTER_NEAREST);
  const cv::Mat brows = any_of(classes, {kFirstBrow, kSecondBrow}),
                eyes = any_of(classes, {kFirstEye, kSecondEye, kGlasses}), nose = any_of(classes, {kNose}),
                mouth = any_of(classes, {kMouth, kUpperLip, kLowerLip});
  const cv::Mat face = any_of(classes, {kSkin}) | brows | eyes | nose | mouth;
  // Lowest priority first: each later part overwrites what it covers.
  regions.setTo(int(SketchPart::InnerFace), face);
  regions.setTo(int(SketchPart::NeckClothes), any_of(classes, {kNeck, kCloth, kNecklace}));
  regions.setTo(int(SketchPart::Hair), any_of(classes, {kHair, kHat}));
  regions.setTo(int(SketchPart::Ears), any_of(classes, {kFirstEar, kSecondEar, kEarring}));
  if (cv::countNonZero(face) > 0) regions.setTo(int(SketchPart::FaceOutline), edge_band(face, kOutlineBandPx));
  regions.setTo(int(SketchPart::Mouth), grown(mouth, kFeatureReachPx));
  regions.setTo(int(SketchPart::Nose), grown(nose, kFeatureReachPx));
  regions.setTo(int(SketchPart::Eyes), grown(eyes, kFeatureReachPx));
  regions.setTo(int(SketchPart::Brows), grown(brows, kFeatureReachPx));
  return regions;
}

SketchPartsAgreement compare_by_part(const cv::Mat& ours, const cv::Mat& reference_in_ours, const cv::Mat& parsed,
                                     double mm_per_px, double tol, bool with_overlay) {
  CV_Assert(ours.type() == CV_8UC1 && reference_in_ours.type() == CV_8UC1 && ours.size() == reference_in_ours.size());
  SketchPartsAgreement out;
  const cv::Size size = ours.size();
  const cv::Mat mine = thin_ink(ours < 128), theirs = thin_ink(reference_in_ours < 128);
  cv::Mat to_mine, to_theirs;
  cv::distanceTransform(mine == 0, to_mine, cv::DIST_L2, 3);
  cv::distanceTransform(theirs == 0, to_theirs, cv::DIST_L2, 3);
  const cv::Mat regions = part_regions(parsed, size);
  cv::Mat classes = parsed.empty() ? cv::Mat(size, CV_8UC1, cv::Scalar(int(kBackground))) : parsed;
  if (classes.size() != size) cv::resize(parsed, classes, size, 0, 0, cv::INTER_NEAREST);
  const cv::Mat person = classes != int(kBackground);
  cv::Mat to_person;
  cv::distanceTransform(~person, to_person, cv::DIST_L2, 3);
  if (with_overlay) {
    out.overlay.create(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
      for (int x = 0; x < size.width; ++x) out.overlay.at<cv::Vec3b>(y, x) = kTint[regions.at<uint8_t>(y, x)];
  }
  int on_background = 0;
  for (int y = 0; y < size.height; ++y) {
    const int band = y < 0.3 * size.height ? 0 : y < 0.7 * size.height ? 1 : 2;
    for (int x = 0; x < size.width; ++x) {
      const int part = regions.at<uint8_t>(y, x);
      if (theirs.at<uint8_t>(y, x)) {
        const bool matched = to_mine.at<float>(y, x) <= tol;
        for (LineCounts* c : {&out.parts[std::size_t(part)], &out.bands[std::size_t(band)], &out.whole}) {
          ++c->reference_px;
          c->reference_matched_px += matched;
        }
        if (!person.at<uint8_t>(y, x) && to_person.at<float>(y, x) > tol) ++on_background;
        if (with_overlay) out.overlay.at<cv::Vec3b>(y, x) = matched ? cv::Vec3b(0, 0, 0) : cv::Vec3b(0, 0, 230);
      }
      if (mine.at<uint8_t>(y, x)) {
        const bool matched = to_theirs.at<float>(y, x) <= tol;
        for (LineCounts* c : {&out.parts[std::size_t(part)], &out.bands[std::size_t(band)], &out.whole}) {
          ++c->ours_px;
          c->ours_matched_px += matched;
        }
        if (with_overlay && !matched) out.overlay.at<cv::Vec3b>(y, x) = cv::Vec3b(230, 90, 0);
        if (with_overlay && matched) out.overlay.at<cv::Vec3b>(y, x) = cv::Vec3b(0, 0, 0);
      }
    }
  }
  out.reference_on_background_share = out.whole.reference_px > 0 ? double(on_background) / out.whole.reference_px : 0;
  const cv::Mat hair = (classes == int(kHair)) | (classes == int(kHat));
  const PieceLengths ours_pieces = piece_lengths(mine, hair, mm_per_px, kShortPieceMm),
                     their_pieces = piece_lengths(theirs, hair, mm_per_px, kShortPieceMm);
  out.ours_hair_short_share = ours_pieces.short_share;
  out.reference_hair_short_share = their_pieces.short_share;
  out.ours_hair_half_length_mm = ours_pieces.half_length_mm;
  out.reference_hair_half_length_mm = their_pieces.half_length_mm;
  return out;
}

}  // namespace aisketch
