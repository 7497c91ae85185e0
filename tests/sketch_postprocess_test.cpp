// The paper's post-processing steps, one by one.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"
#include "vision/sketch_postprocess.hpp"

namespace aisketch {
namespace {

FaceLandmarks open_eyes() {
  FaceLandmarks lm;
  for (int first : {36, 42}) {
    const double cx = first == 36 ? 100 : 200, cy = 100;
    const std::array<cv::Point2d, 6> eye = {cv::Point2d(cx - 20, cy), {cx - 8, cy - 8}, {cx + 8, cy - 8}, {cx + 20, cy},
                                            {cx + 8, cy + 8},         {cx - 8, cy + 8}};
    for (int k = 0; k < 6; ++k) lm.points[std::size_t(first + k)] = eye[std::size_t(k)];
  }
  return lm;
}

TEST(SketchPostprocess, EyeballRenewalFillsBlankEyesOnly) {
  const FaceLandmarks lm = open_eyes();
  cv::Mat sketch(200, 300, CV_8UC1, cv::Scalar(255));
  cv::circle(sketch, {200, 100}, 3, cv::Scalar(0), -1);  // the second eye already has a pupil
  EXPECT_EQ(renew_eyeballs(sketch, lm), 1);
  EXPECT_EQ(sketch.at<uchar>(100, 100), 0);
  EXPECT_EQ(sketch.at<uchar>(100, 120), 255);
  EXPECT_EQ(renew_eyeballs(sketch, lm), 0);  // idempotent

  FaceLandmarks closed = lm;
  for (int i : {37, 38}) closed.points[std::size_t(i)].y = 99;
  for (int i : {40, 41}) closed.points[std::size_t(i)].y = 101;
  cv::Mat blank(200, 300, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(renew_eyeballs(blank, closed), 1);  // only the open second eye
  EXPECT_EQ(blank.at<uchar>(100, 100), 255);
}

// A filled eye becomes lids and a pupil: less ink, the pupil at the centre, the lids along the
// landmarks, white between them; an eye drawn as lines and a closed eye are left alone.
TEST(SketchPostprocess, FilledEyesAreRedrawnAsLidsAndAPupil) {
  const FaceLandmarks lm = open_eyes();
  cv::Mat sketch(200, 300, CV_8UC1, cv::Scalar(255));
  cv::ellipse(sketch, {100, 100}, {22, 10}, 0, 0, 360, cv::Scalar(0), -1);  // first eye: a blob
  cv::ellipse(sketch, {200, 100}, {20, 8}, 0, 0, 360, cv::Scalar(0), 2);    // second eye: an outline
  const cv::Mat before = sketch.clone();
  EXPECT_EQ(open_filled_eyes(sketch, lm), 1);
  EXPECT_EQ(sketch.at<uchar>(100, 100), 0) << "pupil";
  EXPECT_EQ(sketch.at<uchar>(92, 92), 0) << "upper lid through landmark 37";
  EXPECT_EQ(sketch.at<uchar>(100, 86), 255) << "white between pupil and the eye's corner";
  cv::Mat first = sketch(cv::Rect(70, 80, 60, 40)) < 128, first_before = before(cv::Rect(70, 80, 60, 40)) < 128;
  EXPECT_LT(cv::countNonZero(first), cv::countNonZero(first_before));
  EXPECT_EQ(cv::norm(sketch(cv::Rect(170, 80, 60, 40)), before(cv::Rect(170, 80, 60, 40)), cv::NORM_L1), 0.0)
      << "the outlined eye is untouched";
  EXPECT_EQ(open_filled_eyes(sketch, lm), 0) << "idempotent";

  FaceLandmarks closed = lm;
  for (int i : {37, 38}) closed.points[std::size_t(i)].y = 99;
  for (int i : {40, 41}) closed.points[std::size_t(i)].y = 101;
  cv::Mat blob(200, 300, CV_8UC1, cv::Scalar(255));
  cv::ellipse(blob, {100, 100}, {22, 4}, 0, 0, 360, cv::Scalar(0), -1);
  EXPECT_EQ(open_filled_eyes(blob, closed), 0);
}

// Random strokes around a person-shaped parsing: every stroke wholly beside the grown person goes,
// every stroke on the person or crossing into them stays, whatever their number and place.
TEST(SketchPostprocess, InkBesideThePersonIsDroppedAndInkOnThemKept) {
  cv::RNG rng(17);
  for (int trial = 0; trial < 25; ++trial) {
    cv::Mat classes(300, 240, CV_8UC1, cv::Scalar(kBackground));
    cv::ellipse(classes, {120, 140}, {60, 80}, 0, 0, 360, cv::Scalar(kSkin), -1);
    cv::Mat grown;
    cv::dilate(classes != kBackground, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {21, 21}));
    cv::Mat sketch(classes.size(), CV_8UC1, cv::Scalar(255)), expected;
    cv::Mat beside_ink = cv::Mat::zeros(classes.size(), CV_8UC1);
    int beside = 0;
    for (int k = 0; k < 12; ++k) {
      cv::Mat one(classes.size(), CV_8UC1, cv::Scalar(255));
      const cv::Point a(rng.uniform(0, 240), rng.uniform(0, 300)),
          b = a + cv::Point(rng.uniform(-30, 30), rng.uniform(-30, 30));
      cv::line(one, a, b, cv::Scalar(0), 2);
      // Keep the strokes apart, so each is one component.
      cv::Mat grown_ink, existing = sketch < 128;
      cv::dilate(one < 128, grown_ink, cv::Mat(), {-1, -1}, 2);
      if (cv::countNonZero(grown_ink & existing) > 0) continue;
      const int total = cv::countNonZero(one < 128), outside = cv::countNonZero((one < 128) & ~grown);
      if (outside > 0.8 * total && outside < total) continue;  // borderline strokes prove nothing either way
      sketch.setTo(0, one < 128);
      if (outside == total) ++beside, beside_ink.setTo(255, one < 128);
    }
    expected = sketch.clone();
    expected.setTo(255, beside_ink);
    EXPECT_EQ(drop_background_ink(sketch, classes), beside) << trial;
    EXPECT_EQ(cv::norm(sketch, expected, cv::NORM_L1), 0.0)
        << trial << ": exactly the strokes wholly beside the person went";
  }
  cv::Mat empty_classes, sketch(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_EQ(drop_background_ink(sketch, empty_classes), 0) << "no parsing: nothing is known to be beside the person";
}

// Random strokes of random lengths over a region (the hair, say) and beside it: exactly the strokes
// no longer than the limit and mostly inside the region go; long ones, and short ones outside, stay.
TEST(SketchPostprocess, ShortDashesOfARegionsTextureAreDroppedAndLongStrokesKept) {
  cv::RNG rng(19);
  int dropped_total = 0, kept_short = 0, kept_long = 0;
  for (int trial = 0; trial < 30; ++trial) {
    cv::Mat region(300, 240, CV_8UC1, cv::Scalar(0));
    cv::rectangle(region, {20, 20}, {220, 150}, cv::Scalar(255), -1);
    const int limit = rng.uniform(10, 50);
    cv::Mat sketch(region.size(), CV_8UC1, cv::Scalar(255)), expected;
    cv::Mat dash_ink = cv::Mat::zeros(region.size(), CV_8UC1);
    int dashes = 0;
    for (int k = 0; k < 15; ++k) {
      cv::Mat one(region.size(), CV_8UC1, cv::Scalar(255));
      const int reach = k % 2 ? limit : 70;  // half of them about as short as the limit
      const cv::Point a(rng.uniform(5, 235), rng.uniform(5, 295)),
          b = a + cv::Point(rng.uniform(-reach, reach), rng.uniform(-reach, reach));
      cv::line(one, a, b, cv::Scalar(0), 3);
      cv::Mat grown_ink, existing = sketch < 128;
      cv::dilate(one < 128, grown_ink, cv::Mat(), {-1, -1}, 2);
      if (cv::countNonZero(grown_ink & existing) > 0) continue;  // each stroke its own component
      const cv::Rect box = cv::boundingRect(one < 128);
      const int total = cv::countNonZero(one < 128), inside = cv::countNonZero((one < 128) & region);
      if (std::abs(inside - 0.5 * total) < 0.1 * total || std::abs(std::max(box.width, box.height) - limit) < 2)
        continue;  // borderline
      sketch.setTo(0, one < 128);
      const bool dash = std::max(box.width, box.height) <= limit && inside > 0.5 * total;
      if (dash)
        ++dashes, dash_ink.setTo(255, one < 128);
      else if (std::max(box.width, box.height) <= limit)
        ++kept_short;
      else
        ++kept_long;
    }
    expected = sketch.clone();
    expected.setTo(255, dash_ink);
    EXPECT_EQ(drop_texture_dashes(sketch, region, limit), dashes) << trial;
    EXPECT_EQ(cv::norm(sketch, expected, cv::NORM_L1), 0.0)
        << trial << ": exactly the short strokes in the region went";
    dropped_total += dashes;
  }
  EXPECT_GT(dropped_total, 30);
  EXPECT_GT(kept_short, 10) << "short strokes outside the region were tried";
  EXPECT_GT(kept_long, 30);
  // A region mask at another size is scaled to the sketch's; no region or no limit changes nothing.
  cv::Mat sketch(100, 100, CV_8UC1, cv::Scalar(255));
  cv::line(sketch, {40, 40}, {50, 45}, cv::Scalar(0), 3);
  cv::Mat half(50, 50, CV_8UC1, cv::Scalar(255));
  cv::Mat s = sketch.clone();
  EXPECT_EQ(drop_texture_dashes(s, cv::Mat(), 40), 0);
  EXPECT_EQ(drop_texture_dashes(s, half, 0), 0);
  EXPECT_EQ(cv::countNonZero(s != sketch), 0);
  EXPECT_EQ(drop_texture_dashes(s, half, 40), 1);
  EXPECT_EQ(cv::countNonZero(s < 128), 0);
}

TEST(SketchPostprocess, InkBeyondThePhotoIsDropped) {
  cv::Mat sketch(100, 80, CV_8UC1, cv::Scalar(255));
  cv::line(sketch, {0, 50}, {79, 50}, cv::Scalar(0), 3);  // crosses into the band beyond the photo
  cv::circle(sketch, {40, 20}, 8, cv::Scalar(0), 2);
  cv::Mat outside(100, 80, CV_8UC1, cv::Scalar(0));
  outside.colRange(0, 10).setTo(255);
  const int ink_before = cv::countNonZero(sketch < 128);
  cv::Mat s = sketch.clone();
  const int cleared = drop_ink_outside_photo(s, outside);
  EXPECT_EQ(cleared, cv::countNonZero((sketch < 128) & outside));
  EXPECT_EQ(cv::countNonZero(s < 128), ink_before - cleared);
  EXPECT_EQ(cv::countNonZero((s < 128) & outside), 0);
  EXPECT_EQ(cv::countNonZero((s != sketch) & (outside == 0)), 0) << "ink on the photo is kept";
  // A mask at another size is scaled to the sketch's; an empty one changes nothing.
  cv::Mat half;
  cv::resize(outside, half, {40, 50}, 0, 0, cv::INTER_NEAREST);
  cv::Mat s2 = sketch.clone();
  EXPECT_EQ(drop_ink_outside_photo(s2, half), cleared);
  cv::Mat s3 = sketch.clone();
  EXPECT_EQ(drop_ink_outside_photo(s3, cv::Mat()), 0);
  EXPECT_EQ(cv::countNonZero(s3 != sketch), 0);
}

TEST(SketchPostprocess, StyleFusionTakesOnlyTheHair) {
  cv::Mat classes(100, 100, CV_8UC1, cv::Scalar(kSkin));
  classes(cv::Rect(0, 0, 100, 30)).setTo(kHair);
  const cv::Mat base(100, 100, CV_8UC1, cv::Scalar(255)), other(100, 100, CV_8UC1, cv::Scalar(0));
  const cv::Mat fused = fuse_hair_style(base, other, classes);
  EXPECT_EQ(fused.at<uchar>(10, 50), 0);
  EXPECT_EQ(fused.at<uchar>(80, 50), 255);
  EXPECT_EQ(cv::countNonZero(fused(cv::Rect(0, 40, 100, 60)) == 0), 0);
}

TEST(SketchPostprocess, LocalBrowsReplaceTheBrowRegionThinned) {
  cv::Mat classes(100, 200, CV_8UC1, cv::Scalar(kSkin));
  classes(cv::Rect(20, 40, 60, 12)).setTo(kFirstBrow);
  cv::Mat global(100, 200, CV_8UC1, cv::Scalar(255));
  global(cv::Rect(20, 40, 60, 12)).setTo(0);  // a heavy global brow
  cv::line(global, {0, 90}, {199, 90}, cv::Scalar(0), 1);
  LocalSketch brow{cv::Rect(10, 30, 80, 30), cv::Mat(30, 80, CV_8UC1, cv::Scalar(255))};
  cv::line(brow.sketch, {10, 15}, {70, 15}, cv::Scalar(0), 5);  // a thick local stroke, thinned on paste
  const cv::Mat out = replace_brows(global, classes, {brow, std::nullopt});
  const cv::Mat ink = out == 0;
  EXPECT_EQ(cv::countNonZero(ink.row(90)), 200);  // outside the region: untouched
  for (int x = 25; x < 75; x += 5) EXPECT_EQ(cv::countNonZero(ink(cv::Rect(x, 35, 1, 25))), 1) << x;  // one pixel thick
  const cv::Mat kept = replace_brows(global, classes, {std::nullopt, std::nullopt});
  EXPECT_EQ(cv::countNonZero(kept != global), 0);
}

}  // namespace
}  // namespace aisketch
