// How our sketch agrees with a reference sketch of the same photo part by part (issue 38): both as
// centre lines in our frame (the reference registered into it), each line pixel given to one part of
// our face parsing, and per part the F-score, recall and precision at a pixel tolerance; the same by
// fixed bands of the aligned frame (so that a parsing error cannot hide a loss); the share of the
// reference's lines that lie on what our parsing calls background (hair lost to the backdrop); and
// how fragmented the hair's lines are (the share of its centre-line length in pieces under 5 mm).
//
// Parts, first match wins: a facial feature (brows, eyes with glasses, nose, mouth with the lips)
// within kFeatureReachPx of its parsed class (a lid's or lip's line lies on the class's edge); the
// face outline, the band of kOutlineBandPx either side of the face's edge (skin and features against
// anything else: jaw, cheeks, hairline); the ears; the hair (with a hat); the neck and clothes (with a
// necklace); the inside of the face (skin: cheek folds, wrinkles); the background. Pixels; lengths in
// millimetres through mm_per_px (the drawing's scale).
#pragma once

#include <array>
#include <string>

#include <opencv2/core.hpp>

namespace aisketch {

enum class SketchPart { Brows, Eyes, Nose, Mouth, FaceOutline, Ears, Hair, NeckClothes, InnerFace, Background };
constexpr int kSketchPartCount = 10;
const char* sketch_part_name(SketchPart p);  // "brows", "eyes", …, "face_outline", "neck_clothes"

// The fixed bands of the aligned frame, by height: top 30 % (mostly hair), middle to 70 %, bottom.
enum class FrameBand { Top, Middle, Bottom };
constexpr int kFrameBandCount = 3;
const char* frame_band_name(FrameBand b);  // "top", "middle", "bottom"

struct LineCounts {
  int reference_px = 0, reference_matched_px = 0;  // the reference's line pixels, those with ours within tolerance
  int ours_px = 0, ours_matched_px = 0;            // ours, those with the reference's within tolerance
  double recall() const { return reference_px > 0 ? double(reference_matched_px) / reference_px : 0.0; }
  double precision() const { return ours_px > 0 ? double(ours_matched_px) / ours_px : 0.0; }
  double f() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
  bool empty() const { return reference_px == 0 && ours_px == 0; }
};

struct SketchPartsAgreement {
  std::array<LineCounts, kSketchPartCount> parts;
  std::array<LineCounts, kFrameBandCount> bands;
  LineCounts whole;
  // Of the reference's line pixels, those on our background farther than the tolerance from the
  // person (every class but the background): what the reference draws where we think nothing is.
  double reference_on_background_share = 0;
  // In the hair (a piece counts there when most of it lies in the hair, hat included): the share of
  // the centre-line length in 8-connected pieces shorter than kShortPieceMm; −1 without hair lines.
  double ours_hair_short_share = -1, reference_hair_short_share = -1;
  // The same pieces' length-weighted median (mm): half the hair's line length lies in pieces at least
  // this long, a measure of fragmentation that does not hang on one threshold; −1 without hair lines.
  double ours_hair_half_length_mm = -1, reference_hair_half_length_mm = -1;
  // Where each line pixel went (CV_8UC3, BGR, our frame): paper white; matched lines of both black;
  // the reference's missed lines red; our stray lines blue; each part's region tinted faintly.
  cv::Mat overlay;
};

constexpr int kFeatureReachPx = 4;
constexpr int kOutlineBandPx = 6;
constexpr double kShortPieceMm = 5.0;

// ours, reference_in_ours: CV_8UC1 sketches (ink < 128) of one size; classes: our parsing
// (FaceClass values, vision/face_parsing.hpp), resized to the sketch if need be; mm_per_px: the
// drawing's scale. With empty classes every pixel is background.
SketchPartsAgreement compare_by_part(const cv::Mat& ours, const cv::Mat& reference_in_ours, const cv::Mat& classes,
                                     double mm_per_px, double tolerance_px = 3.0, bool with_overlay = false);

// The region each part covers in our frame (CV_8UC1 of SketchPart values), as compare_by_part assigns
// a line pixel: for the per-part crops of the benchmark's picture grid, and for tests.
cv::Mat part_regions(const cv::Mat& classes, cv::Size size);

}  // namespace aisketch
