#include "vision/landmark_parser.hpp"

#include <cmath>
#include <future>

#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

using Poly = std::vector<cv::Point>;

cv::Point pt(const cv::Point2d& p) { return {int(std::lround(p.x)), int(std::lround(p.y))}; }

Poly polygon(const FaceLandmarks& lm, std::initializer_list<int> idx) {
  Poly out;
  for (int i : idx) out.push_back(pt(lm.points[std::size_t(i)]));
  return out;
}

void fill(cv::Mat& m, const Poly& p, int value) {
  if (p.size() >= 3) cv::fillPoly(m, std::vector<Poly>{p}, cv::Scalar(value), cv::LINE_8);
}

double eye_distance(const FaceLandmarks& lm) { return cv::norm(lm.second_eye() - lm.first_eye()); }

// Brow band: the landmarks trace the brow's upper middle; the band reaches a little above and more below.
Poly brow_polygon(const FaceLandmarks& lm, int first, double ed) {
  Poly top, bottom;
  for (int i = first; i < first + 5; ++i) {
    const cv::Point2d p = lm.points[std::size_t(i)];
    top.push_back(pt(p + cv::Point2d(0, -0.05 * ed)));
    bottom.push_back(pt(p + cv::Point2d(0, 0.11 * ed)));
  }
  top.insert(top.end(), bottom.rbegin(), bottom.rend());
  return top;
}

Poly nose_polygon(const FaceLandmarks& lm, double ed) {
  const auto& p = lm.points;
  const double w = 0.07 * ed;
  return {pt(p[27] + cv::Point2d(-w, 0)),      pt(p[27] + cv::Point2d(w, 0)),
          pt(p[30] + cv::Point2d(1.4 * w, 0)), pt(p[35] + cv::Point2d(0.6 * w, -0.3 * w)),
          pt(p[34] + cv::Point2d(0, 0.3 * w)), pt(p[33] + cv::Point2d(0, 0.4 * w)),
          pt(p[32] + cv::Point2d(0, 0.3 * w)), pt(p[31] + cv::Point2d(-0.6 * w, -0.3 * w)),
          pt(p[30] + cv::Point2d(-1.4 * w, 0))};
}

// Lab colour model; lightness is down-weighted so shading on one surface stays one class.
struct ColourModel {
  cv::Vec3d mean{0, 0, 0};
  cv::Matx33d inverse = cv::Matx33d::eye();
  int samples = 0;

  static ColourModel fit(const cv::Mat& lab, const cv::Mat& where) {
    ColourModel m;
    std::vector<cv::Vec3d> px;
    for (int y = 0; y < lab.rows; ++y) {
      for (int x = 0; x < lab.cols; ++x) {
        if (where.at<uchar>(y, x)) {
          const cv::Vec3b v = lab.at<cv::Vec3b>(y, x);
          px.emplace_back(v[0] * 0.5, v[1], v[2]);
        }
      }
    }
    m.samples = int(px.size());
    if (px.size() < 20) return m;
    for (int pass = 0; pass < 2; ++pass) {
      cv::Vec3d mu(0, 0, 0);
      for (const auto& v : px) mu += v;
      mu *= 1.0 / double(px.size());
      cv::Matx33d cov = cv::Matx33d::zeros();
      for (const auto& v : px) {
        const cv::Vec3d d = v - mu;
        cov += cv::Matx33d(d[0] * d[0], d[0] * d[1], d[0] * d[2], d[1] * d[0], d[1] * d[1], d[1] * d[2], d[2] * d[0],
                           d[2] * d[1], d[2] * d[2]);
      }
      cov *= 1.0 / double(px.size());
      for (int k = 0; k < 3; ++k) cov(k, k) += 4.0;  // JPEG noise floor
      m.mean = mu;
      m.inverse = cov.inv(cv::DECOMP_CHOLESKY);
      if (pass == 0) {  // drop outliers (stray eyebrow, shadow) and refit
        std::vector<cv::Vec3d> kept;
        for (const auto& v : px) {
          if (m.distance(v) < 3.0) kept.push_back(v);
        }
        if (kept.size() >= 20) px.swap(kept);
      }
    }
    return m;
  }
  double distance(const cv::Vec3d& v) const {
    const cv::Vec3d d = v - mean;
    return std::sqrt((d.t() * (inverse * d))(0));
  }
  double distance(const cv::Vec3b& lab) const { return distance(cv::Vec3d(lab[0] * 0.5, lab[1], lab[2])); }
  bool valid() const { return samples >= 20; }
};

cv::Mat fill_holes(const cv::Mat& mask) {
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::floodFill(padded, cv::Point(0, 0), cv::Scalar(128));
  cv::Mat outside = padded(cv::Rect(1, 1, mask.cols, mask.rows)) == 128;
  return ~outside;
}

cv::Mat component_at(const cv::Mat& mask, cv::Point seed) {
  cv::Mat labels;
  cv::connectedComponents(mask, labels, 8, CV_32S);
  seed.x = std::clamp(seed.x, 0, mask.cols - 1);
  seed.y = std::clamp(seed.y, 0, mask.rows - 1);
  const int id = labels.at<int>(seed);
  if (id == 0) return mask.clone();
  return labels == id;
}

}  // namespace

std::vector<cv::Point> face_outline(const FaceLandmarks& lm, double forehead_ratio) {
  const auto& p = lm.points;
  Poly out;
  for (int i = 0; i <= 16; ++i) out.push_back(pt(p[std::size_t(i)]));
  double brow_y = p[17].y;
  for (int i = 17; i <= 26; ++i) brow_y = std::min(brow_y, p[std::size_t(i)].y);
  const double top_y = brow_y - forehead_ratio * (p[8].y - brow_y);
  const cv::Point2d a = p[16], b = p[0];
  const cv::Point2d centre((a.x + b.x) / 2, (a.y + b.y) / 2);
  const double rx = std::abs(a.x - b.x) / 2, ry = std::max(1.0, centre.y - top_y);
  for (int k = 1; k < 24; ++k) {
    const double t = CV_PI * k / 24.0;  // from the second jaw end over the top to the first
    out.push_back(pt(cv::Point2d(centre.x + rx * std::cos(t), centre.y - ry * std::sin(t))));
  }
  return out;
}

cv::Mat LandmarkParser::person_mask(const cv::Mat& img, const FaceLandmarks& lm) const {
  if (options_.segmenter) {
    cv::Mat fg = options_.segmenter->person_mask(img);
    cv::Mat face_core = cv::Mat::zeros(img.size(), CV_8UC1);
    fill(face_core, face_outline(lm, options_.forehead_ratio), 255);
    const int k = std::max(3, int(0.15 * eye_distance(lm))) | 1;
    cv::erode(face_core, face_core, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k)));
    fg |= face_core;
    return fill_holes(component_at(fg, pt(lm.points[30])));
  }
  const double s = std::min(1.0, double(options_.grabcut_width) / img.cols);
  cv::Mat small;
  cv::resize(img, small, {}, s, s, cv::INTER_AREA);
  const FaceLandmarks l = lm.transformed(cv::Matx23d(s, 0, 0, 0, s, 0));
  const double ed = eye_distance(l);
  const auto& p = l.points;
  const cv::Point2d chin = p[8];
  const double cx = (p[0].x + p[16].x) / 2, half_jaw = std::abs(p[16].x - p[0].x) / 2;
  const Poly face = face_outline(l, options_.forehead_ratio);

  cv::Mat mask(small.size(), CV_8UC1, cv::Scalar(cv::GC_PR_BGD));
  // Head and hair may reach well beyond the face; shoulders widen below the chin to the bottom edge.
  cv::ellipse(mask, pt({cx, (p[19].y + chin.y) / 2 - 0.35 * ed}),
              cv::Size(int(1.6 * half_jaw), int(1.25 * (chin.y - p[19].y) + 0.3 * ed)), 0, 0, 360,
              cv::Scalar(cv::GC_PR_FGD), -1);
  const double neck_top = chin.y - 0.2 * ed;
  fill(mask,
       {pt({cx - 0.75 * half_jaw, neck_top}), pt({cx + 0.75 * half_jaw, neck_top}),
        pt({cx + 2.6 * half_jaw, double(mask.rows)}), pt({cx - 2.6 * half_jaw, double(mask.rows)})},
       cv::GC_PR_FGD);
  // Certain background: the top strip and the upper side strips (never the bottom, where clothes touch the frame).
  const int b = std::max(2, int(0.03 * small.cols));
  mask(cv::Rect(0, 0, mask.cols, b)).setTo(cv::GC_BGD);
  const int side_h = std::clamp(int(chin.y), 0, mask.rows);
  if (side_h > 0) {
    mask(cv::Rect(0, 0, b, side_h)).setTo(cv::GC_BGD);
    mask(cv::Rect(mask.cols - b, 0, b, side_h)).setTo(cv::GC_BGD);
  }
  // Certain foreground: the inner face and a neck core.
  cv::Mat face_mask = cv::Mat::zeros(small.size(), CV_8UC1);
  fill(face_mask, face, 255);
  cv::erode(face_mask, face_mask,
            cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                      cv::Size(std::max(3, int(0.15 * ed)) | 1, std::max(3, int(0.15 * ed)) | 1)));
  mask.setTo(cv::GC_FGD, face_mask);
  const cv::Rect neck_core =
      cv::Rect(pt({cx - 0.3 * half_jaw, chin.y}), pt({cx + 0.3 * half_jaw, chin.y + 0.35 * ed})) &
      cv::Rect(0, 0, mask.cols, mask.rows);
  if (neck_core.area() > 0) mask(neck_core).setTo(cv::GC_FGD);

  cv::Mat bgd, fgd;
  // GrabCut seeds its colour models with k-means on the thread's RNG: fix it so a photo always parses the same.
  const uint64 saved = cv::theRNG().state;
  cv::theRNG().state = 0x5EEDu;
  cv::grabCut(small, mask, cv::Rect(), bgd, fgd, options_.grabcut_iterations, cv::GC_INIT_WITH_MASK);
  cv::theRNG().state = saved;
  cv::Mat fg = (mask == cv::GC_FGD) | (mask == cv::GC_PR_FGD);
  cv::morphologyEx(fg, fg, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  fg = fill_holes(component_at(fg, pt({cx, (p[30].y)})));

  cv::Mat up, out;
  cv::resize(fg, up, img.size(), 0, 0, cv::INTER_LINEAR);
  cv::GaussianBlur(up, up, cv::Size(0, 0), 1.0 / s);
  cv::threshold(up, out, 127, 255, cv::THRESH_BINARY);
  return out;
}

namespace {

// OpenCV builds its 8-bit BGR→Lab look-up tables in software floating point on the first conversion
// (bit-exact across machines; about 0.15 s), unguarded against a second thread doing the same: one
// conversion of one pixel on a thread started once fills them, and every conversion here waits for it.
const std::shared_future<void>& lab_tables() {
  static const std::shared_future<void> filled = std::async(std::launch::async, [] {
                                                   const cv::Mat one(1, 1, CV_8UC3, cv::Scalar(0, 0, 0));
                                                   cv::Mat lab;
                                                   cv::cvtColor(one, lab, cv::COLOR_BGR2Lab);
                                                 }).share();
  return filled;
}

}  // namespace

LandmarkParser::LandmarkParser(LandmarkParserOptions options) : options_(std::move(options)) { lab_tables(); }

cv::Mat LandmarkParser::parse(const cv::Mat& img, const FaceLandmarks& lm) const {
  const cv::Mat person = person_mask(img, lm);
  const auto& p = lm.points;
  const double ed = eye_distance(lm);
  const cv::Point2d chin = p[8];
  const double cx = (p[0].x + p[16].x) / 2;
  const double eye_y = (lm.first_eye().y + lm.second_eye().y) / 2;
  cv::Mat lab;
  lab_tables().wait();
  cv::cvtColor(img, lab, cv::COLOR_BGR2Lab);

  cv::Mat face = cv::Mat::zeros(img.size(), CV_8UC1);
  fill(face, face_outline(lm, options_.forehead_ratio), 255);
  cv::Mat features = cv::Mat::zeros(img.size(), CV_8UC1);  // parts that are not plain skin
  for (const Poly& part : {brow_polygon(lm, 17, ed), brow_polygon(lm, 22, ed), polygon(lm, {36, 37, 38, 39, 40, 41}),
                           polygon(lm, {42, 43, 44, 45, 46, 47}), nose_polygon(lm, ed),
                           polygon(lm, {48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59})}) {
    fill(features, part, 255);
  }
  cv::dilate(features, features, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));

  // Skin colour from the cheeks: below the eyes, above the mouth, inside the jaw, off the nose.
  cv::Mat cheeks = cv::Mat::zeros(img.size(), CV_8UC1);
  fill(cheeks, polygon(lm, {1, 2, 3, 4, 48, 31, 35, 54, 12, 13, 14, 15}), 255);
  cheeks.rowRange(0, std::clamp(int(eye_y + 0.2 * ed), 0, img.rows)).setTo(0);
  cheeks.setTo(0, features);
  const ColourModel skin = ColourModel::fit(lab, cheeks & person);

  // Hair colour from a band just above the estimated forehead and beside the temples.
  const Poly outline = face_outline(lm, options_.forehead_ratio);
  cv::Mat outer = cv::Mat::zeros(img.size(), CV_8UC1);
  fill(outer, outline, 255);
  cv::Mat grown;
  cv::dilate(outer, grown,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(int(0.4 * ed) | 1, int(0.4 * ed) | 1)));
  cv::Mat hair_band = grown & ~outer & person;
  hair_band.rowRange(std::clamp(int(eye_y), 0, img.rows), img.rows).setTo(0);
  cv::Mat not_skin = cv::Mat::zeros(img.size(), CV_8UC1);
  if (skin.valid()) {
    for (int y = 0; y < img.rows; ++y) {
      for (int x = 0; x < img.cols; ++x)
        not_skin.at<uchar>(y, x) = skin.distance(lab.at<cv::Vec3b>(y, x)) > options_.skin_distance ? 255 : 0;
    }
  }
  const ColourModel hair = ColourModel::fit(lab, hair_band & not_skin);
  cv::Mat bottom = cv::Mat::zeros(img.size(), CV_8UC1);
  bottom.rowRange(std::max(0, int(img.rows * 0.92)), img.rows).setTo(255);
  const ColourModel cloth = ColourModel::fit(lab, bottom & person & not_skin);

  cv::Mat classes = cv::Mat::zeros(img.size(), CV_8UC1);
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      if (!person.at<uchar>(y, x)) continue;
      const cv::Vec3b v = lab.at<cv::Vec3b>(y, x);
      const bool skin_like = skin.valid() && !not_skin.at<uchar>(y, x);
      const bool in_face = face.at<uchar>(y, x) != 0;
      uint8_t c;
      if (in_face) {
        c = (skin_like || y > p[19].y) ? kSkin : kHair;  // bangs over the forehead are hair
      } else if (y < chin.y) {
        const bool ear_height = y > p[17].y && y < p[3].y;
        if (skin_like && ear_height)
          c = x < cx ? kFirstEar : kSecondEar;
        else if (skin_like)
          c = kSkin;
        else
          c = kHair;
      } else {
        // Below the chin the nearest colour model decides; a shaded neck is still nearer skin than cloth.
        const double ds = skin.valid() ? skin.distance(v) : 1e9, dh = hair.valid() ? hair.distance(v) : 1e9,
                     dc = cloth.valid() ? cloth.distance(v) : 5e8;
        if (skin_like || (ds < dh && ds < dc && ds < 2.0 * options_.skin_distance))
          c = kNeck;
        else
          c = dh < dc ? kHair : kCloth;
      }
      classes.at<uchar>(y, x) = c;
    }
  }
  cv::medianBlur(classes, classes, 7);
  classes.setTo(0, ~person);

  // Facial parts come from the landmarks and win over the colour classes.
  const cv::Mat face_area = face.clone();
  auto paint = [&](const Poly& poly, int c) {
    cv::Mat m = cv::Mat::zeros(img.size(), CV_8UC1);
    fill(m, poly, 255);
    classes.setTo(c, m & face_area);
  };
  paint(nose_polygon(lm, ed), kNose);
  paint(brow_polygon(lm, 17, ed), kFirstBrow);
  paint(brow_polygon(lm, 22, ed), kSecondBrow);
  paint(polygon(lm, {36, 37, 38, 39, 40, 41}), kFirstEye);
  paint(polygon(lm, {42, 43, 44, 45, 46, 47}), kSecondEye);
  paint(polygon(lm, {48, 49, 50, 51, 52, 53, 54, 64, 63, 62, 61, 60}), kUpperLip);
  paint(polygon(lm, {54, 55, 56, 57, 58, 59, 48, 60, 67, 66, 65, 64}), kLowerLip);
  paint(polygon(lm, {60, 61, 62, 63, 64, 65, 66, 67}), kMouth);
  return classes;
}

}  // namespace aisketch
