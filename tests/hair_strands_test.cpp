// Hair strands (vision/hair_strands.hpp): on synthetic hair with stripes of a known direction the
// strands run along the stripes, stay in the hair, keep their spacing from each other and from the
// sketch's ink; flat hair gets none; random hair and random ink keep those invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/hair_strands.hpp"

namespace aisketch {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A gray photo with stripes at `angle_deg` (their run, not their gradient), `period` px apart, plus noise.
cv::Mat striped_photo(cv::Size size, double angle_deg, double period, double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, noise);
  const double a = angle_deg * kPi / 180.0, nx = -std::sin(a), ny = std::cos(a);  // across the stripes
  cv::Mat photo(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) {
      const double v = 110 + 60 * std::sin(2 * kPi * (x * nx + y * ny) / period) + n(rng);
      photo.at<cv::Vec3b>(y, x) = cv::Vec3b::all(cv::saturate_cast<uchar>(v));
    }
  return photo;
}

double min_distance_between_strands(const std::vector<Strand>& strands) {
  double best = 1e9;
  for (std::size_t i = 0; i < strands.size(); ++i)
    for (std::size_t j = i + 1; j < strands.size(); ++j)
      for (const auto& p : strands[i])
        for (const auto& q : strands[j]) best = std::min(best, double(cv::norm(p - q)));
  return best;
}

TEST(HairStrands, NamesParseAndRefuse) {
  for (const std::string& name : hair_source_names()) EXPECT_EQ(to_string(parse_hair_source(name)), name);
  EXPECT_THROW(parse_hair_source("curly"), InputError);
}

TEST(HairStrands, FollowTheStripes) {
  std::mt19937 rng(5);
  const cv::Size size(240, 200);
  const cv::Mat photo = striped_photo(size, 30, 9, 4, rng);
  cv::Mat hair = cv::Mat::zeros(size, CV_8UC1);
  cv::rectangle(hair, cv::Rect(20, 20, 200, 160), cv::Scalar(255), cv::FILLED);
  HairStrandOptions o;
  const auto strands = trace_hair_strands(photo, hair, {}, o);
  ASSERT_GE(strands.size(), 5u);
  const double a = 30 * kPi / 180.0;
  const cv::Point2f along(float(std::cos(a)), float(std::sin(a)));
  for (const Strand& s : strands) {
    EXPECT_GE(double(s.size() - 1), o.min_length_px);
    for (std::size_t i = 1; i < s.size(); ++i) {
      const cv::Point2f d = s[i] - s[i - 1];
      EXPECT_NEAR(std::abs(d.dot(along)) / cv::norm(d), 1.0, 0.03) << "each step runs along the stripes";
    }
    for (const auto& p : s) {
      const double inset = o.inset_px;
      EXPECT_GE(p.x, 20 + inset - 1);
      EXPECT_LE(p.x, 219 - inset + 1);
      EXPECT_GE(p.y, 20 + inset - 1);
      EXPECT_LE(p.y, 179 - inset + 1);
    }
  }
  EXPECT_GE(min_distance_between_strands(strands), o.stop_ratio * o.min_separation_px - 1.0);
}

TEST(HairStrands, FlatHairHasNone) {
  const cv::Mat photo(cv::Size(200, 200), CV_8UC3, cv::Scalar::all(60));
  cv::Mat hair = cv::Mat::zeros(photo.size(), CV_8UC1);
  cv::circle(hair, {100, 100}, 80, cv::Scalar(255), cv::FILLED);
  EXPECT_TRUE(trace_hair_strands(photo, hair, {}).empty());
  cv::Mat sketch(photo.size(), CV_8UC1, cv::Scalar(255));
  const HairStrandStats stats = draw_hair_strands(sketch, photo, hair, HairSource::strands);
  EXPECT_EQ(stats.strands, 0);
  EXPECT_EQ(cv::countNonZero(sketch == 0), 0);
}

TEST(HairStrands, KeepClearOfTheSketchsInk) {
  std::mt19937 rng(9);
  const cv::Size size(240, 200);
  const cv::Mat photo = striped_photo(size, 0, 8, 3, rng);
  cv::Mat hair(size, CV_8UC1, cv::Scalar(255));
  cv::Mat sketch(size, CV_8UC1, cv::Scalar(255));
  cv::line(sketch, {10, 100}, {230, 100}, cv::Scalar(0), 2);  // a network line along the stripes
  cv::line(sketch, {120, 10}, {120, 190}, cv::Scalar(0), 2);  // and one across them
  HairStrandOptions o;
  const auto strands = trace_hair_strands(photo, hair, sketch, o);
  ASSERT_FALSE(strands.empty());
  cv::Mat paper = sketch != 0, distance;
  cv::distanceTransform(paper, distance, cv::DIST_L2, 3);
  for (const Strand& s : strands)
    for (const auto& p : s)
      EXPECT_GE(distance.at<float>(cv::Point(p)), o.stop_ratio * o.min_separation_px - 1.5)
          << "a strand ends where it meets the network's lines";
}

TEST(HairStrands, TracedClearsTheInnerLinesAndKeepsTheOutline) {
  std::mt19937 rng(3);
  const cv::Size size(240, 200);
  const cv::Mat photo = striped_photo(size, 60, 10, 3, rng);
  cv::Mat hair = cv::Mat::zeros(size, CV_8UC1);
  cv::rectangle(hair, cv::Rect(30, 30, 180, 140), cv::Scalar(255), cv::FILLED);
  cv::Mat sketch(size, CV_8UC1, cv::Scalar(255));
  cv::rectangle(sketch, cv::Rect(30, 30, 180, 140), cv::Scalar(0), 2);  // the outline
  cv::circle(sketch, {120, 100}, 20, cv::Scalar(0), 2);                 // a patch's outline inside
  HairStrandOptions o;
  const HairStrandStats stats = draw_hair_strands(sketch, photo, hair, HairSource::traced, o);
  EXPECT_GT(stats.cleared_px, 100);
  EXPECT_GT(stats.strands, 0);
  EXPECT_GT(stats.length_px, stats.strands * o.min_length_px - 1);
  EXPECT_EQ(cv::countNonZero(sketch(cv::Rect(30, 30, 180, 1)) == 0), 180) << "the outline's top edge stays";
  EXPECT_EQ(sketch.at<uchar>(30 + 70, 30), 0) << "and its left";
}

TEST(HairStrands, BadInputsChangeNothing) {
  std::mt19937 rng(1);
  const cv::Mat photo = striped_photo({100, 100}, 10, 8, 2, rng);
  const cv::Mat hair(photo.size(), CV_8UC1, cv::Scalar(255));
  cv::Mat sketch(photo.size(), CV_8UC1, cv::Scalar(255)), before = sketch.clone();
  EXPECT_EQ(draw_hair_strands(sketch, photo, hair, HairSource::network).strands, 0);
  cv::Mat small(50, 50, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(draw_hair_strands(sketch, photo, small, HairSource::strands).strands, 0) << "sizes differ";
  cv::Mat colour(photo.size(), CV_8UC3, cv::Scalar::all(255));
  EXPECT_EQ(draw_hair_strands(colour, photo, hair, HairSource::strands).strands, 0);
  HairStrandOptions bad;
  bad.max_separation_px = 1;  // below the minimum
  EXPECT_EQ(draw_hair_strands(sketch, photo, hair, HairSource::strands, bad).strands, 0);
  EXPECT_EQ(cv::countNonZero(sketch != before), 0);
  EXPECT_TRUE(trace_hair_strands(cv::Mat(), hair, {}).empty());
  EXPECT_TRUE(trace_hair_strands(photo, cv::Mat::zeros(photo.size(), CV_8UC1), {}).empty()) << "no hair";
}

// Random hair (an ellipse), random stripes and noise, random ink: every strand lies in the hair,
// is long enough, keeps its distance from the others and from the ink, and drawing changes only the
// hair (grown by the line's width).
TEST(HairStrands, RandomHairKeepsTheInvariants) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t traced = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const cv::Size size(160 + int(u(rng) * 100), 160 + int(u(rng) * 100));
    const cv::Mat photo = striped_photo(size, u(rng) * 180, 6 + u(rng) * 10, u(rng) * 20, rng);
    cv::Mat hair = cv::Mat::zeros(size, CV_8UC1);
    cv::ellipse(hair, {size.width / 2, size.height / 2}, {int(30 + u(rng) * 40), int(30 + u(rng) * 40)}, u(rng) * 180,
                0, 360, cv::Scalar(255), cv::FILLED);
    cv::Mat sketch(size, CV_8UC1, cv::Scalar(255));
    for (int k = 0; k < 3; ++k)
      cv::line(sketch, {int(u(rng) * size.width), int(u(rng) * size.height)},
               {int(u(rng) * size.width), int(u(rng) * size.height)}, cv::Scalar(0), 2);
    HairStrandOptions o;
    o.min_separation_px = 8 + u(rng) * 8;
    o.max_separation_px = o.min_separation_px + u(rng) * 20;
    o.min_length_px = 20 + u(rng) * 30;
    const auto strands = trace_hair_strands(photo, hair, sketch, o);
    traced += strands.size();
    cv::Mat paper = sketch != 0, ink_distance, inside;
    cv::distanceTransform(paper, ink_distance, cv::DIST_L2, 3);
    cv::erode(hair, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * o.inset_px + 1, 2 * o.inset_px + 1}));
    for (const Strand& s : strands) {
      EXPECT_GE(double(s.size() - 1), o.min_length_px);
      EXPECT_LE(double(s.size() - 1), o.max_length_px + 1);
      for (const auto& p : s) {
        const cv::Point q(int(std::lround(p.x)), int(std::lround(p.y)));
        ASSERT_TRUE(q.inside(cv::Rect({}, size)));
        EXPECT_TRUE(inside.at<uchar>(q)) << "trial " << trial;
        EXPECT_GE(ink_distance.at<float>(q), o.stop_ratio * o.min_separation_px - 1.5) << "trial " << trial;
      }
    }
    EXPECT_GE(min_distance_between_strands(strands), o.stop_ratio * o.min_separation_px - 1.0) << "trial " << trial;
    const cv::Mat before = sketch.clone();
    draw_hair_strands(sketch, photo, hair, HairSource::strands, o);
    cv::Mat grown;
    cv::dilate(hair, grown, cv::getStructuringElement(cv::MORPH_RECT, {2 * o.line_px + 1, 2 * o.line_px + 1}));
    EXPECT_EQ(cv::countNonZero((sketch != before) & ~grown), 0) << "trial " << trial;
    EXPECT_EQ(cv::countNonZero((sketch != before) & (before == 0)), 0) << "only ink is added, trial " << trial;
  }
  EXPECT_GT(traced, 24u) << "the trials trace strands at all";
}

}  // namespace
}  // namespace aisketch
