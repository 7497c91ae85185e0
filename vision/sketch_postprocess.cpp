#include "vision/sketch_postprocess.hpp"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/ink_thinning.hpp"
#include "vision/face_parsing.hpp"

namespace aisketch {

cv::Mat replace_brows(const cv::Mat& sketch, const cv::Mat& classes,
                      const std::array<std::optional<LocalSketch>, 2>& brows) {
  cv::Mat out = sketch.clone();
  const std::array<int, 2> cls = {kFirstBrow, kSecondBrow};
  for (std::size_t i = 0; i < 2; ++i) {
    if (!brows[i] || brows[i]->sketch.empty()) continue;
    const cv::Rect r = brows[i]->region & cv::Rect(0, 0, sketch.cols, sketch.rows);
    if (r.area() == 0) continue;
    cv::Mat region = class_mask(classes, {cls[i]});
    cv::dilate(region, region, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
    const cv::Mat ink = binary_picture(brows[i]->sketch, 0.5) == 0;
    cv::Mat pasted(sketch.size(), CV_8UC1, cv::Scalar(255));
    const cv::Mat placed = ~(brows[i]->filled ? ink : thin_ink(ink));
    placed(r - brows[i]->region.tl()).copyTo(pasted(r));
    pasted.copyTo(out, region);
  }
  return out;
}

int open_filled_eyes(cv::Mat& sketch, const FaceLandmarks& lm, double fill_limit) {
  int redrawn = 0;
  const cv::Rect frame(0, 0, sketch.cols, sketch.rows);
  for (int first : {36, 42}) {
    std::vector<cv::Point> eye;
    for (int k = 0; k < 6; ++k)
      eye.emplace_back(int(std::lround(lm.points[std::size_t(first + k)].x)),
                       int(std::lround(lm.points[std::size_t(first + k)].y)));
    const double width = cv::norm(eye[3] - eye[0]);
    const double opening = 0.5 * (cv::norm(eye[1] - eye[5]) + cv::norm(eye[2] - eye[4]));
    if (width < 6 || opening < 0.18 * width) continue;  // too small to redraw, or closed
    const cv::Rect box = cv::boundingRect(eye) & frame;
    if (box.area() == 0) continue;
    cv::Mat inside = cv::Mat::zeros(sketch.size(), CV_8UC1);
    cv::fillConvexPoly(inside, eye, cv::Scalar(255));
    const int area = cv::countNonZero(inside(box));
    if (area == 0 || cv::countNonZero((sketch(box) < 128) & inside(box)) < fill_limit * area) continue;
    // Clear the eye and a rim of a tenth of its width, then lids and pupil.
    const int rim = std::max(1, int(std::lround(0.1 * width)));
    cv::dilate(inside, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * rim + 1, 2 * rim + 1}));
    sketch.setTo(255, inside);
    const int thick = std::max(2, int(std::lround(width / 20)));
    const std::vector<cv::Point> upper = {eye[0], eye[1], eye[2], eye[3]}, lower = {eye[3], eye[4], eye[5], eye[0]};
    cv::polylines(sketch, std::vector<std::vector<cv::Point>>{upper, lower}, false, cv::Scalar(0), thick, cv::LINE_8);
    const cv::Point2d c = first == 36 ? lm.first_eye() : lm.second_eye();
    cv::circle(sketch, {int(std::lround(c.x)), int(std::lround(c.y))}, std::max(2, int(std::lround(0.35 * opening))),
               cv::Scalar(0), -1, cv::LINE_8);
    ++redrawn;
  }
  return redrawn;
}

int renew_eyeballs(cv::Mat& sketch, const FaceLandmarks& lm) {
  int drawn = 0;
  for (int first : {36, 42}) {
    const auto& p = lm.points;
    const cv::Point2d c = first == 36 ? lm.first_eye() : lm.second_eye();
    const double width = cv::norm(p[std::size_t(first + 3)] - p[std::size_t(first)]);
    const double opening = 0.5 * (cv::norm(p[std::size_t(first + 1)] - p[std::size_t(first + 5)]) +
                                  cv::norm(p[std::size_t(first + 2)] - p[std::size_t(first + 4)]));
    if (width <= 0 || opening < 0.18 * width) continue;  // a closed eye gets no pupil
    const int r = std::max(2, int(std::lround(0.3 * opening)));
    const cv::Point centre(int(std::lround(c.x)), int(std::lround(c.y)));
    const cv::Rect box =
        cv::Rect(centre.x - r, centre.y - r, 2 * r + 1, 2 * r + 1) & cv::Rect(0, 0, sketch.cols, sketch.rows);
    if (box.area() == 0) continue;
    cv::Mat disk = cv::Mat::zeros(box.size(), CV_8UC1);
    cv::circle(disk, centre - box.tl(), r, cv::Scalar(255), -1);
    cv::Mat ink = sketch(box) == 0;
    if (cv::countNonZero(ink & disk) > 0) continue;
    cv::circle(sketch, centre, r, cv::Scalar(0), -1, cv::LINE_8);
    ++drawn;
  }
  return drawn;
}

cv::Mat grown_person_mask(const cv::Mat& classes, cv::Size size, int grow_px) {
  cv::Mat person = classes != kBackground;
  if (person.size() != size) cv::resize(person, person, size, 0, 0, cv::INTER_NEAREST);
  if (grow_px > 0)
    cv::dilate(person, person, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * grow_px + 1, 2 * grow_px + 1}));
  return person;
}

namespace {

// Per label of `labels` (n of them, 0 the paper): how many of its pixels `mask` marks.
std::vector<int> labelled_pixels_in(const cv::Mat& labels, int n, const cv::Mat& mask) {
  std::vector<int> count(std::size_t(n), 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (l[x] > 0 && m[x]) ++count[std::size_t(l[x])];
  }
  return count;
}

// Clears from the sketch the ink components marked in `drop`; returns how many that is.
int clear_components(cv::Mat& sketch, const cv::Mat& labels, const std::vector<uchar>& drop) {
  const int dropped = int(std::count(drop.begin(), drop.end(), uchar(1)));
  if (dropped == 0) return 0;
  cv::Mat ink = sketch < 128;
  const cv::Mat before = ink.clone();
  clear_labelled(ink, labels, drop);
  sketch.setTo(255, before != ink);
  return dropped;
}

}  // namespace

int drop_background_ink(cv::Mat& sketch, const cv::Mat& classes, int grow_px, double outside_share) {
  if (classes.empty() || sketch.empty()) return 0;
  const cv::Mat person = grown_person_mask(classes, sketch.size(), grow_px);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(sketch < 128, labels, stats, centroids, 8, CV_32S);
  const std::vector<int> outside = labelled_pixels_in(labels, n, person == 0);
  std::vector<uchar> drop(std::size_t(n), 0);
  for (int k = 1; k < n; ++k)
    drop[std::size_t(k)] = outside[std::size_t(k)] > outside_share * stats.at<int>(k, cv::CC_STAT_AREA);
  return clear_components(sketch, labels, drop);
}

int drop_texture_dashes(cv::Mat& sketch, const cv::Mat& region, int max_extent_px, double inside_share) {
  if (region.empty() || sketch.empty() || max_extent_px <= 0) return 0;
  cv::Mat in = region;
  if (in.size() != sketch.size()) cv::resize(region, in, sketch.size(), 0, 0, cv::INTER_NEAREST);
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(sketch < 128, labels, stats, centroids, 8, CV_32S);
  const std::vector<int> inside = labelled_pixels_in(labels, n, in);
  std::vector<uchar> drop(std::size_t(n), 0);
  for (int k = 1; k < n; ++k) {
    const bool short_dash =
        std::max(stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT)) <= max_extent_px;
    drop[std::size_t(k)] = short_dash && inside[std::size_t(k)] > inside_share * stats.at<int>(k, cv::CC_STAT_AREA);
  }
  return clear_components(sketch, labels, drop);
}

int drop_ink_outside_photo(cv::Mat& sketch, const cv::Mat& outside) {
  if (outside.empty() || sketch.empty()) return 0;
  cv::Mat mask = outside;
  if (mask.size() != sketch.size()) cv::resize(outside, mask, sketch.size(), 0, 0, cv::INTER_NEAREST);
  const cv::Mat cleared = (sketch < 128) & mask;
  const int n = cv::countNonZero(cleared);
  sketch.setTo(255, cleared);
  return n;
}

cv::Mat fuse_hair_style(const cv::Mat& base, const cv::Mat& hair_style, const cv::Mat& classes) {
  cv::Mat hair = class_mask(classes, {kHair});
  cv::dilate(hair, hair, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::Mat out = base.clone();
  hair_style.copyTo(out, hair);
  return out;
}

}  // namespace aisketch
