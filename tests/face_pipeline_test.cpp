// Detection on the project's own face photo, the universal path, alignment geometry on synthetic
// landmarks, parsing classes, background removal and the sparsity mask M′.
#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "tests/support/synthetic_photos.hpp"
#include "tests/support/synthetic_sketches.hpp"
#include "vision/face_alignment.hpp"
#include "vision/landmark_parser.hpp"
#include "vision/portrait_masks.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace aisketch {
namespace {

const FaceLandmarker& landmarker() {
  static const FaceLandmarker instance;
  return instance;
}

double iou(const cv::Mat& a, const cv::Mat& b) {
  const double inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? inter / uni : 1.0;
}

TEST(FaceDetection, FindsTheProjectsFaceWithEyesWhereTheyAreDrawn) {
  for (double scale : {1.0, 0.5, 2.0}) {
    const auto face = testing::synthetic_face(scale);
    const auto lm = landmarker().detect(face.photo);
    ASSERT_TRUE(lm.has_value()) << "scale " << scale;
    EXPECT_LT(cv::norm(lm->first_eye() - face.first_eye), 4.0 * scale) << "scale " << scale;
    EXPECT_LT(cv::norm(lm->second_eye() - face.second_eye), 4.0 * scale) << "scale " << scale;
    EXPECT_TRUE(lm->box.contains((face.first_eye + face.second_eye) * 0.5));
  }
}

TEST(FaceDetection, TheLargestFaceWins) {
  const auto big = testing::synthetic_face(1.0, 3), small = testing::synthetic_face(0.5, 4);
  cv::Mat canvas(640, 512 + 256 + 40, CV_8UC3, cv::Scalar(180, 180, 180));
  small.photo.copyTo(canvas(cv::Rect(0, 100, small.photo.cols, small.photo.rows)));
  big.photo.copyTo(canvas(cv::Rect(256 + 40, 0, big.photo.cols, big.photo.rows)));
  const auto lm = landmarker().detect(canvas);
  ASSERT_TRUE(lm.has_value());
  EXPECT_LT(cv::norm(lm->first_eye() - (big.first_eye + cv::Point2d(296, 0))), 5.0);
}

TEST(FaceDetection, NoFaceOrATinyOneTakesTheUniversalPath) {
  EXPECT_FALSE(landmarker().detect(cv::Mat(300, 300, CV_8UC3, cv::Scalar(200, 200, 200))).has_value());
  const auto tiny = testing::synthetic_face(0.12);  // a face of about 30 px
  EXPECT_FALSE(landmarker().detect(tiny.photo).has_value());

  PortraitPipeline pipeline({}, std::make_unique<XdogSynthesizer>());
  cv::Mat drawing;
  cv::cvtColor(testing::random_line_drawing(5, {400, 500}, 30, 3).image, drawing, cv::COLOR_GRAY2BGR);
  const PortraitResult r = pipeline.run(drawing);
  EXPECT_TRUE(r.universal);
  EXPECT_TRUE(r.classes.empty());
  EXPECT_EQ(r.aligned.cols, 512);
  ASSERT_EQ(r.candidates.size(), 1u);
  EXPECT_EQ(r.candidates[0].sketch.size(), r.aligned.size());
  EXPECT_GT(cv::countNonZero(r.candidates[0].sketch == 0), 500);  // the drawing's lines come through
}

TEST(FaceAlignment, EyesLandOnTheTargetsForRandomSimilarities) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-0.6, 0.6), scale(0.3, 3.0), shift(-400, 400);
  const AlignmentSpec spec;
  for (int trial = 0; trial < 500; ++trial) {
    const double a = angle(rng), s = scale(rng);
    const cv::Point2d e1(shift(rng), shift(rng));
    const cv::Point2d e2 = e1 + s * 100 * cv::Point2d(std::cos(a), std::sin(a));
    const cv::Matx23d m = eye_similarity(e1, e2, spec.first_eye, spec.second_eye);
    const cv::Point2d m1(m(0, 0) * e1.x + m(0, 1) * e1.y + m(0, 2), m(1, 0) * e1.x + m(1, 1) * e1.y + m(1, 2));
    const cv::Point2d m2(m(0, 0) * e2.x + m(0, 1) * e2.y + m(0, 2), m(1, 0) * e2.x + m(1, 1) * e2.y + m(1, 2));
    ASSERT_LT(cv::norm(m1 - spec.first_eye), 1e-9);
    ASSERT_LT(cv::norm(m2 - spec.second_eye), 1e-9);
    // A similarity: equal column norms, orthogonal columns, no reflection.
    EXPECT_NEAR(m(0, 0), m(1, 1), 1e-12);
    EXPECT_NEAR(m(0, 1), -m(1, 0), 1e-12);
  }
  EXPECT_EQ(aligned_size({512, 512}, spec), cv::Size(512, 512));
  EXPECT_EQ(aligned_size({800, 1000}, spec), cv::Size(512, 680));
  EXPECT_EQ(aligned_size({1000, 800}, spec), cv::Size(512, 512));
}

TEST(FaceAlignment, AWarpedPhotoPutsThePupilsOnTheTargets) {
  const auto face = testing::synthetic_face(1.0);
  // Rotate and shrink the photo, then align it with the known (transformed) eye positions.
  const cv::Mat rot = cv::getRotationMatrix2D({256, 320}, 12.0, 0.7);
  cv::Mat tilted;
  cv::warpAffine(face.photo, tilted, rot, face.photo.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const cv::Matx23d r(rot);
  FaceLandmarks lm;
  auto map = [&](cv::Point2d p) {
    return cv::Point2d(r(0, 0) * p.x + r(0, 1) * p.y + r(0, 2), r(1, 0) * p.x + r(1, 1) * p.y + r(1, 2));
  };
  for (int i = 0; i < 6; ++i)
    lm.points[std::size_t(36 + i)] = map(face.first_eye), lm.points[std::size_t(42 + i)] = map(face.second_eye);
  const AlignedFace a = align_face(tilted, lm);
  EXPECT_EQ(a.image.size(), cv::Size(512, 680));  // the source is 4:5, so the 3:4 crop
  for (const cv::Point2d target : {AlignmentSpec{}.first_eye, AlignmentSpec{}.second_eye}) {
    cv::Mat gray;
    cv::cvtColor(a.image(cv::Rect(int(target.x) - 15, int(target.y) - 15, 31, 31)), gray, cv::COLOR_BGR2GRAY);
    cv::Point dark;
    cv::GaussianBlur(gray, gray, {0, 0}, 2.0);
    cv::minMaxLoc(gray, nullptr, nullptr, &dark);
    EXPECT_LT(cv::norm(cv::Point2d(dark) - cv::Point2d(15, 15)), 2.5) << target;
  }
}

// A photo cropped narrow around the face: the aligned crop reaches beyond it on both sides. `outside`
// marks exactly the pixels that map outside the photo (up to the interpolation's one-pixel seam),
// and the border repeated there is blurred instead of streaked.
TEST(FaceAlignment, TheCropBeyondThePhotoIsMarkedAndBlurred) {
  const auto face = testing::synthetic_face(1.0);
  FaceLandmarks lm;
  for (int i = 0; i < 6; ++i)
    lm.points[std::size_t(36 + i)] = face.first_eye, lm.points[std::size_t(42 + i)] = face.second_eye;
  const AlignedFace whole = align_face(face.photo, lm);
  const int margin = int(std::min(face.first_eye.x, face.photo.cols - face.second_eye.x) * 0.6);
  const cv::Rect keep(margin, 0, face.photo.cols - 2 * margin, face.photo.rows);
  cv::Mat narrow = face.photo(keep).clone();
  // Horizontal detail at the photo's left edge, which a plain repeated border would smear into streaks.
  for (int y = 0; y < narrow.rows; y += 8) narrow.row(y).colRange(0, 3).setTo(cv::Scalar(0, 0, 0));
  FaceLandmarks shifted = lm;
  for (auto& p : shifted.points) p.x -= margin;
  const AlignedFace a = align_face(narrow, shifted);
  ASSERT_FALSE(a.outside.empty());
  EXPECT_GT(cv::countNonZero(a.outside), whole.outside.empty() ? 0 : cv::countNonZero(whole.outside) + 1000)
      << "the narrow photo leaves more beyond it";
  ASSERT_EQ(a.outside.size(), a.image.size());
  const cv::Matx23d& t = a.transform;
  const double det = t(0, 0) * t(1, 1) - t(0, 1) * t(1, 0);
  int wrong = 0, checked = 0;
  for (int y = 0; y < a.image.rows; y += 7) {
    for (int x = 0; x < a.image.cols; x += 7) {
      // Aligned → source, by the inverse of the similarity.
      const double dx = x - t(0, 2), dy = y - t(1, 2);
      const double sx = (t(1, 1) * dx - t(0, 1) * dy) / det, sy = (-t(1, 0) * dx + t(0, 0) * dy) / det;
      const bool beyond = sx < -1 || sy < -1 || sx > narrow.cols || sy > narrow.rows;
      const bool within = sx > 1 && sy > 1 && sx < narrow.cols - 2 && sy < narrow.rows - 2;
      if (!beyond && !within) continue;
      ++checked;
      wrong += (a.outside.at<uchar>(y, x) != 0) != beyond;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_EQ(wrong, 0);
  // Left of the photo the rows no longer alternate between the black marks and the face's colour.
  cv::Mat gray;
  cv::cvtColor(a.image, gray, cv::COLOR_BGR2GRAY);
  double worst_step = 0;
  for (int y = 1; y < gray.rows; ++y) {
    if (!a.outside.at<uchar>(y, 2) || !a.outside.at<uchar>(y - 1, 2)) continue;
    worst_step = std::max(worst_step, std::abs(double(gray.at<uchar>(y, 2)) - gray.at<uchar>(y - 1, 2)));
  }
  EXPECT_LT(worst_step, 20.0);
  AlignmentSpec unblurred;
  unblurred.outside_blur_px = 0;
  const AlignedFace streaked = align_face(narrow, shifted, unblurred);
  EXPECT_EQ(cv::countNonZero(streaked.outside != a.outside), 0);
}

class ParsedFace : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    face_ = new testing::SyntheticFace(testing::synthetic_face());
    const auto lm = landmarker().detect(face_->photo);
    ASSERT_TRUE(lm.has_value());
    aligned_ = new AlignedFace(align_face(face_->photo, *lm));
    classes_ = new cv::Mat(LandmarkParser().parse(aligned_->image, aligned_->landmarks));
  }
  static void TearDownTestSuite() {
    delete face_;
    delete aligned_;
    delete classes_;
  }
  static int at(cv::Point2d p) { return classes_->at<uchar>(cv::Point(int(p.x), int(p.y))); }
  static inline testing::SyntheticFace* face_ = nullptr;
  static inline AlignedFace* aligned_ = nullptr;
  static inline cv::Mat* classes_ = nullptr;
};

TEST_F(ParsedFace, EveryPartHasItsCelebAMaskClass) {
  const auto& p = aligned_->landmarks.points;
  EXPECT_EQ(at(aligned_->landmarks.first_eye()), kFirstEye);
  EXPECT_EQ(at(aligned_->landmarks.second_eye()), kSecondEye);
  EXPECT_EQ(at(p[19] + cv::Point2d(0, 3)), kFirstBrow);
  EXPECT_EQ(at(p[24] + cv::Point2d(0, 3)), kSecondBrow);
  EXPECT_EQ(at((p[30] + p[33]) * 0.5), kNose);
  EXPECT_EQ(at((p[51] + p[62]) * 0.5), kUpperLip);
  EXPECT_EQ(at((p[57] + p[66]) * 0.5), kLowerLip);
  EXPECT_EQ(at((p[2] + p[31]) * 0.5), kSkin);
  EXPECT_EQ(at({10, 10}), kBackground);
  EXPECT_EQ(at({501, 10}), kBackground);
  EXPECT_EQ(at({256, 60}), kHair);
  EXPECT_EQ(at({256, 640}), kCloth);
  EXPECT_EQ(at({120, 660}), kCloth);
  EXPECT_EQ(at({256, p[8].y + 25}), kNeck);
  double lo, hi;
  cv::minMaxLoc(*classes_, &lo, &hi);
  EXPECT_LT(hi, kFaceClassCount);
}

TEST_F(ParsedFace, BackgroundRemovalMatchesTheTrueSilhouette) {
  cv::Mat truth;
  cv::warpAffine(face_->person, truth, cv::Mat(aligned_->transform), aligned_->image.size(), cv::INTER_NEAREST,
                 cv::BORDER_REPLICATE);
  const cv::Mat person = *classes_ != kBackground;
  EXPECT_GT(iou(person, truth), 0.93);
  const cv::Mat white = remove_background(aligned_->image, *classes_);
  EXPECT_EQ(white.at<cv::Vec3b>(10, 10), cv::Vec3b(255, 255, 255));
  EXPECT_EQ(white.at<cv::Vec3b>(300, 256), aligned_->image.at<cv::Vec3b>(300, 256));
}

TEST_F(ParsedFace, APlainBackgroundIsKeptAndAClutteredOneRemoved) {
  const auto run = [](const cv::Mat& photo, BackgroundMode mode) {
    PortraitOptions o;
    o.background = mode;
    return PortraitPipeline(o, std::make_unique<XdogSynthesizer>()).preprocess(photo);
  };
  const PortraitResult plain = run(face_->photo, BackgroundMode::automatic);
  ASSERT_FALSE(plain.universal);
  EXPECT_LT(plain.background_clutter, 0.02);
  EXPECT_FALSE(plain.background_removed);
  EXPECT_EQ(cv::norm(plain.portrait, plain.aligned, cv::NORM_INF), 0.0);

  // Random lines on the backdrop only: a cluttered background.
  cv::Mat busy = face_->photo.clone();
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> x(0, busy.cols - 1), y(0, busy.rows - 1), grey(0, 255);
  for (int i = 0; i < 600; ++i) cv::line(busy, {x(rng), y(rng)}, {x(rng), y(rng)}, cv::Scalar::all(grey(rng)), 1);
  face_->photo.copyTo(busy, face_->person);
  const PortraitResult cluttered = run(busy, BackgroundMode::automatic);
  ASSERT_FALSE(cluttered.universal);
  EXPECT_GT(cluttered.background_clutter, PortraitOptions{}.clutter_limit);
  EXPECT_TRUE(cluttered.background_removed);
  EXPECT_EQ(cluttered.portrait.at<cv::Vec3b>(10, 10), cv::Vec3b(255, 255, 255));

  EXPECT_FALSE(run(busy, BackgroundMode::keep).background_removed);
  const PortraitResult removed = run(face_->photo, BackgroundMode::remove);
  EXPECT_TRUE(removed.background_removed);
  EXPECT_EQ(removed.portrait.at<cv::Vec3b>(10, 10), cv::Vec3b(255, 255, 255));

  EXPECT_EQ(parse_background_mode("auto"), BackgroundMode::automatic);
  EXPECT_EQ(parse_background_mode("keep"), BackgroundMode::keep);
  EXPECT_EQ(parse_background_mode("remove"), BackgroundMode::remove);
  EXPECT_THROW(parse_background_mode("white"), InputError);
}

TEST_F(ParsedFace, SparsityMaskIsZeroOnPartsAndBoundariesAndGrowsWithErosion) {
  const cv::Mat m0 = sparsity_mask(*classes_, {0}), m5 = sparsity_mask(*classes_, {5});
  const auto& lm = aligned_->landmarks;
  for (const cv::Mat& m : {m0, m5}) {
    EXPECT_EQ(m.at<uchar>(cv::Point(lm.first_eye())), 0);
    EXPECT_EQ(m.at<uchar>(cv::Point((lm.points[51] + lm.points[62]) * 0.5)), 0);
    EXPECT_EQ(m.at<uchar>(10, 10), 255);
    EXPECT_EQ(m.at<uchar>(cv::Point((lm.points[2] + lm.points[31]) * 0.5)), 255);
  }
  // Every boundary pixel between two classes is zero, and erosion only adds zeros.
  cv::Mat lo, hi;
  cv::erode(*classes_, lo, cv::Mat());
  cv::dilate(*classes_, hi, cv::Mat());
  EXPECT_EQ(cv::countNonZero(m0 & (lo != hi)), 0);
  EXPECT_EQ(cv::countNonZero(m5 & ~m0), 0);
  EXPECT_GT(cv::countNonZero(m0), cv::countNonZero(m5));
}

TEST_F(ParsedFace, TheSamePhotoAlwaysGivesTheSameParsingAndSketch) {
  const LandmarkParser parser;
  const cv::Mat again = parser.parse(aligned_->image, aligned_->landmarks);
  EXPECT_EQ(cv::countNonZero(again != *classes_), 0);
  const PortraitPipeline pipeline({}, std::make_unique<XdogSynthesizer>());
  const cv::Mat first = pipeline.run(face_->photo).candidates[0].sketch,
                second = pipeline.run(face_->photo).candidates[0].sketch;
  EXPECT_EQ(cv::countNonZero(first != second), 0);
}

TEST_F(ParsedFace, StyleFusionTakesTheHairOfTheChosenStyle) {
  PortraitOptions plain, fused;
  plain.alternatives = fused.alternatives = 2;
  fused.hair_style = 2;
  const PortraitResult a = PortraitPipeline(plain, std::make_unique<XdogSynthesizer>()).run(face_->photo);
  const PortraitResult b = PortraitPipeline(fused, std::make_unique<XdogSynthesizer>()).run(face_->photo);
  ASSERT_FALSE(a.universal);
  cv::Mat hair = class_mask(a.classes, {kHair});
  cv::dilate(hair, hair, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  // Outside the hair the first candidate is unchanged; inside it equals the second style.
  EXPECT_EQ(cv::countNonZero((a.candidates[0].sketch != b.candidates[0].sketch) & ~hair), 0);
  EXPECT_EQ(cv::countNonZero((b.candidates[0].sketch != a.candidates[1].sketch) & hair), 0);
  EXPECT_THROW(PortraitPipeline(
                   [] {
                     PortraitOptions o;
                     o.hair_style = 9;
                     return o;
                   }(),
                   std::make_unique<XdogSynthesizer>()),
               InputError);
}

// The hair's strands only add ink, and only on the hair; the skin's dashes only take ink away, and
// only from components lying on the skin or neck; the defaults do neither.
TEST_F(ParsedFace, HairStrandsAndSkinDashesChangeOnlyTheirRegions) {
  PortraitOptions plain, strands, skin;
  strands.hair = HairSource::strands;
  skin.skin_dash_px = 40;
  // Stubble: short dark dashes on the chin, between the lower lip and the chin's landmark, about 20
  // aligned px long (the photo's scale from the alignment's similarity).
  cv::Mat stubbly = face_->photo.clone();
  {
    const auto lm = landmarker().detect(face_->photo);
    ASSERT_TRUE(lm.has_value());
    const cv::Matx23d t = align_face(face_->photo, *lm).transform;
    const double scale = std::sqrt(std::abs(t(0, 0) * t(1, 1) - t(0, 1) * t(1, 0)));  // aligned px per photo px
    const double dash = 20 / scale;
    const cv::Point2d lip = lm->points[57], chin = lm->points[8];
    for (double f : {0.35, 0.65})
      for (double dx : {-1.5, 0.0, 1.5}) {
        const cv::Point2d q = lip + f * (chin - lip) + cv::Point2d(dx * dash, 0);
        cv::line(stubbly, cv::Point(q), cv::Point(q + cv::Point2d(dash * 0.8, dash * 0.2)), cv::Scalar(30, 30, 30),
                 std::max(2, int(dash / 6)));
      }
  }
  const auto run_on = [&](const PortraitOptions& o) {
    return PortraitPipeline(o, std::make_unique<XdogSynthesizer>()).run(stubbly);
  };
  const PortraitResult a = run_on(plain), b = run_on(strands), c = run_on(skin);
  ASSERT_FALSE(a.universal);
  EXPECT_EQ(a.candidates[0].hair_strands.strands, 0);
  EXPECT_EQ(a.candidates[0].skin_dashes_dropped, 0);
  const cv::Mat& base = a.candidates[0].sketch;

  cv::Mat hair = class_mask(a.classes, {kHair});
  const int w = 2 * strands.hair_strands.line_px + 1;
  cv::dilate(hair, hair, cv::getStructuringElement(cv::MORPH_RECT, {w, w}));
  const cv::Mat added = b.candidates[0].sketch != base;
  EXPECT_EQ(cv::countNonZero(added & ~hair), 0) << "strands stay on the hair";
  EXPECT_EQ(cv::countNonZero(added & (base == 0)), 0) << "strands only add ink";
  EXPECT_GT(b.candidates[0].hair_strands.strands, 0) << "the face's hair has a direction to trace";
  EXPECT_GT(cv::countNonZero(added), 0);

  cv::Mat skin_region = class_mask(a.classes, {kSkin, kNeck});
  cv::dilate(skin_region, skin_region, cv::getStructuringElement(cv::MORPH_RECT, {81, 81}));
  const cv::Mat removed = c.candidates[0].sketch != base;
  EXPECT_EQ(cv::countNonZero(removed & ~skin_region), 0) << "only dashes on the skin go";
  EXPECT_EQ(cv::countNonZero(removed & (base != 0)), 0) << "the skin's dashes only take ink away";
  EXPECT_GT(c.candidates[0].skin_dashes_dropped, 0);
  EXPECT_GT(cv::countNonZero(removed), 0);
}

TEST(XdogSynthesizer, DrawsEdgesAsContinuousLinesAndLeavesFlatAreasBlank) {
  cv::Mat photo(300, 300, CV_8UC3, cv::Scalar(230, 230, 230));
  cv::circle(photo, {150, 150}, 80, cv::Scalar(60, 60, 60), -1, cv::LINE_AA);
  const XdogSynthesizer synth;
  for (int style = 0; style < synth.style_count(); ++style) {
    const cv::Mat sketch = synth.synthesize(photo, style);
    ASSERT_EQ(sketch.type(), CV_8UC1);
    const cv::Mat ink = sketch < 128;
    EXPECT_EQ(cv::countNonZero(ink(cv::Rect(0, 0, 40, 40))), 0) << synth.style_name(style);
    EXPECT_EQ(cv::countNonZero(ink(cv::Rect(130, 130, 40, 40))), 0) << synth.style_name(style);
    // The circle's rim is inked all round, as one stroke.
    int covered = 0;
    for (int a = 0; a < 360; a += 5) {
      const cv::Point c(int(150 + 80 * std::cos(a * CV_PI / 180)), int(150 + 80 * std::sin(a * CV_PI / 180)));
      covered += cv::countNonZero(ink(cv::Rect(c.x - 3, c.y - 3, 7, 7))) > 0;
    }
    EXPECT_EQ(covered, 72) << synth.style_name(style);
    cv::Mat labels;
    EXPECT_EQ(cv::connectedComponents(ink, labels, 8), 2) << synth.style_name(style);
  }
}

}  // namespace
}  // namespace aisketch
