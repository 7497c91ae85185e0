// vision/sketch_parts: part-by-part agreement of two sketches in our frame. Hand cases (a synthetic
// face whose hair, eyes and backdrop lines are drawn or left out) and invariants on random drawings:
// the parts and the bands each add up to the whole, a sketch against itself matches everywhere, and
// swapping the two sketches swaps recall and precision part by part.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"
#include "vision/sketch_parts.hpp"

namespace aisketch {
namespace {

constexpr int kSize = 256;

// A face disk of skin with two eye boxes and a mouth, hair above it, clothes below, backdrop elsewhere.
cv::Mat synthetic_classes() {
  cv::Mat c(kSize, kSize, CV_8UC1, cv::Scalar(int(kBackground)));
  cv::rectangle(c, {40, 20, 176, 90}, cv::Scalar(int(kHair)), cv::FILLED);
  cv::ellipse(c, {128, 130}, {70, 85}, 0, 0, 360, cv::Scalar(int(kSkin)), cv::FILLED);
  cv::rectangle(c, {90, 110, 25, 12}, cv::Scalar(int(kFirstEye)), cv::FILLED);
  cv::rectangle(c, {141, 110, 25, 12}, cv::Scalar(int(kSecondEye)), cv::FILLED);
  cv::rectangle(c, {105, 175, 46, 14}, cv::Scalar(int(kUpperLip)), cv::FILLED);
  cv::rectangle(c, {30, 225, 196, 31}, cv::Scalar(int(kCloth)), cv::FILLED);
  return c;
}

cv::Mat blank() { return cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(255)); }

void eyes_and_mouth(cv::Mat& s) {
  cv::ellipse(s, {102, 116}, {13, 6}, 0, 0, 360, cv::Scalar(0), 2);
  cv::ellipse(s, {153, 116}, {13, 6}, 0, 0, 360, cv::Scalar(0), 2);
  cv::line(s, {108, 182}, {148, 182}, cv::Scalar(0), 2);
}

void hair_strands(cv::Mat& s) {
  for (int x = 60; x <= 190; x += 20) cv::line(s, {x, 25}, {x + 10, 95}, cv::Scalar(0), 2);
}

const LineCounts& part(const SketchPartsAgreement& a, SketchPart p) { return a.parts[std::size_t(p)]; }

TEST(SketchParts, ASketchAgainstItselfAgreesInEveryPartItDraws) {
  cv::Mat s = blank();
  eyes_and_mouth(s);
  hair_strands(s);
  cv::ellipse(s, {128, 130}, {70, 85}, 0, 0, 360, cv::Scalar(0), 2);  // the face's outline
  const SketchPartsAgreement a = compare_by_part(s, s, synthetic_classes(), 0.5);
  for (SketchPart p : {SketchPart::Eyes, SketchPart::Mouth, SketchPart::Hair, SketchPart::FaceOutline}) {
    EXPECT_GT(part(a, p).reference_px, 0) << sketch_part_name(p);
    EXPECT_DOUBLE_EQ(part(a, p).f(), 1.0) << sketch_part_name(p);
  }
  EXPECT_DOUBLE_EQ(a.whole.f(), 1.0);
  EXPECT_EQ(a.reference_on_background_share, 0.0);
}

TEST(SketchParts, HairTheReferenceDrawsAndWeDoNotIsAHairLossNotAnEyeLoss) {
  cv::Mat ours = blank(), paper = blank();
  eyes_and_mouth(ours);
  eyes_and_mouth(paper);
  hair_strands(paper);
  const SketchPartsAgreement a = compare_by_part(ours, paper, synthetic_classes(), 0.5);
  EXPECT_DOUBLE_EQ(part(a, SketchPart::Eyes).f(), 1.0);
  EXPECT_DOUBLE_EQ(part(a, SketchPart::Mouth).f(), 1.0);
  EXPECT_EQ(part(a, SketchPart::Hair).recall(), 0.0);
  EXPECT_EQ(part(a, SketchPart::Hair).ours_px, 0);
  // The top band (hair) loses it too, the bottom (the mouth) does not.
  EXPECT_LT(a.bands[std::size_t(FrameBand::Top)].recall(), 0.1);
  EXPECT_DOUBLE_EQ(a.bands[std::size_t(FrameBand::Bottom)].recall(), 1.0);
}

TEST(SketchParts, TheReferencesLinesOnOurBackdropAreCountedOnlyClearOfThePerson) {
  cv::Mat ours = blank(), paper = blank();
  eyes_and_mouth(ours);
  eyes_and_mouth(paper);
  cv::line(paper, {5, 60}, {5, 200}, cv::Scalar(0), 1);  // far out on the backdrop
  const cv::Mat classes = synthetic_classes();
  const SketchPartsAgreement a = compare_by_part(ours, paper, classes, 0.5);
  const LineCounts& bg = part(a, SketchPart::Background);
  ASSERT_GT(bg.reference_px, 0);
  EXPECT_NEAR(a.reference_on_background_share, double(bg.reference_px) / a.whole.reference_px, 1e-12);
  // A line right on the person's edge (the hair's outline the parsing cut a pixel short) is not.
  cv::Mat edge = blank();
  eyes_and_mouth(edge);
  cv::line(edge, {38, 20}, {38, 100}, cv::Scalar(0), 1);
  EXPECT_EQ(compare_by_part(ours, edge, classes, 0.5).reference_on_background_share, 0.0);
}

TEST(SketchParts, DashedHairIsFragmentedAndStrandsAreNot) {
  cv::Mat dashed = blank(), strands = blank();
  hair_strands(strands);
  for (int x = 60; x <= 190; x += 20)
    for (int y = 25; y < 95; y += 8) cv::line(dashed, {x, y}, {x, y + 3}, cv::Scalar(0), 1);  // 2 mm at 0.5 mm/px
  const SketchPartsAgreement a = compare_by_part(dashed, strands, synthetic_classes(), 0.5);
  EXPECT_DOUBLE_EQ(a.ours_hair_short_share, 1.0);
  EXPECT_DOUBLE_EQ(a.reference_hair_short_share, 0.0);
  EXPECT_DOUBLE_EQ(a.ours_hair_half_length_mm, 2.0) << "every dash is 4 px at 0.5 mm";
  EXPECT_GT(a.reference_hair_half_length_mm, 20.0);
  // Without hair lines there is no share.
  cv::Mat bare = blank();
  eyes_and_mouth(bare);
  EXPECT_EQ(compare_by_part(bare, bare, synthetic_classes(), 0.5).ours_hair_short_share, -1.0);
}

TEST(SketchParts, OnRandomDrawingsPartsAndBandsAddUpAndSwappingSwapsRecallAndPrecision) {
  std::mt19937 rng(38);
  std::uniform_int_distribution<int> coord(0, kSize - 1), count(3, 40), width(1, 3);
  const cv::Mat classes = synthetic_classes();
  for (int trial = 0; trial < 40; ++trial) {
    cv::Mat a = blank(), b = blank();
    for (cv::Mat* m : {&a, &b}) {
      const int n = count(rng);
      for (int i = 0; i < n; ++i)
        cv::line(*m, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}, cv::Scalar(0), width(rng));
    }
    // Half the trials without a parsing: everything is background.
    const cv::Mat c = trial % 2 ? classes : cv::Mat();
    const SketchPartsAgreement ab = compare_by_part(a, b, c, 0.4), ba = compare_by_part(b, a, c, 0.4);
    LineCounts parts, bands;
    for (const LineCounts& p : ab.parts)
      parts.reference_px += p.reference_px, parts.reference_matched_px += p.reference_matched_px,
          parts.ours_px += p.ours_px, parts.ours_matched_px += p.ours_matched_px;
    for (const LineCounts& p : ab.bands)
      bands.reference_px += p.reference_px, bands.reference_matched_px += p.reference_matched_px,
          bands.ours_px += p.ours_px, bands.ours_matched_px += p.ours_matched_px;
    for (const LineCounts& s : {parts, bands}) {
      EXPECT_EQ(s.reference_px, ab.whole.reference_px) << trial;
      EXPECT_EQ(s.reference_matched_px, ab.whole.reference_matched_px) << trial;
      EXPECT_EQ(s.ours_px, ab.whole.ours_px) << trial;
      EXPECT_EQ(s.ours_matched_px, ab.whole.ours_matched_px) << trial;
    }
    for (int k = 0; k < kSketchPartCount; ++k) {
      EXPECT_DOUBLE_EQ(ab.parts[std::size_t(k)].recall(), ba.parts[std::size_t(k)].precision()) << trial;
      EXPECT_GE(ab.parts[std::size_t(k)].f(), 0.0);
      EXPECT_LE(ab.parts[std::size_t(k)].f(), 1.0);
    }
    EXPECT_GE(ab.reference_on_background_share, 0.0);
    EXPECT_LE(ab.reference_on_background_share, 1.0);
    if (c.empty()) {
      EXPECT_EQ(ab.parts[std::size_t(SketchPart::Background)].reference_px, ab.whole.reference_px);
    }
    const SketchPartsAgreement self = compare_by_part(a, a, c, 0.4);
    EXPECT_EQ(self.whole.reference_matched_px, self.whole.reference_px);
    EXPECT_EQ(self.whole.ours_matched_px, self.whole.ours_px);
  }
}

TEST(SketchParts, TheRegionsPutTheFeaturesBeforeTheOutlineAndTheOutlineBeforeTheHair) {
  const cv::Mat r = part_regions(synthetic_classes(), {kSize, kSize});
  EXPECT_EQ(r.at<uint8_t>(116, 102), int(SketchPart::Eyes));
  EXPECT_EQ(r.at<uint8_t>(108, 102), int(SketchPart::Eyes)) << "a lid's line just outside the parsed eye";
  EXPECT_EQ(r.at<uint8_t>(130, 58), int(SketchPart::FaceOutline)) << "the jaw's edge";
  EXPECT_EQ(r.at<uint8_t>(50, 60), int(SketchPart::Hair));
  EXPECT_EQ(r.at<uint8_t>(150, 128), int(SketchPart::InnerFace));
  EXPECT_EQ(r.at<uint8_t>(240, 40), int(SketchPart::NeckClothes));
  EXPECT_EQ(r.at<uint8_t>(240, 5), int(SketchPart::Background));
  // Resized parsings are looked up by nearest neighbour.
  const cv::Mat half = part_regions(synthetic_classes(), {kSize / 2, kSize / 2});
  EXPECT_EQ(half.at<uint8_t>(25, 30), int(SketchPart::Hair));
}

}  // namespace
}  // namespace aisketch
