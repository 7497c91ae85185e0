#include "vision/photo_brows.hpp"

#include <vector>

#include <opencv2/imgproc.hpp>

#include "vision/face_parsing.hpp"

namespace aisketch {

namespace {

// The dark side of the band along the brow's landmarks, or an empty Mat when the band holds no brow.
cv::Mat brow_mask(const cv::Mat& gray, const cv::Mat& band, const std::vector<cv::Point>& line,
                  const PhotoBrowOptions& o) {
  std::vector<uchar> values;
  for (int y = 0; y < band.rows; ++y) {
    const uchar* b = band.ptr<uchar>(y);
    const uchar* g = gray.ptr<uchar>(y);
    for (int x = 0; x < band.cols; ++x)
      if (b[x]) values.push_back(g[x]);
  }
  if (values.size() < 20) return {};
  cv::Mat column(int(values.size()), 1, CV_8UC1, values.data()), split;
  const double t = cv::threshold(column, split, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  cv::Mat dark = band & (gray <= t);
  const int dark_px = cv::countNonZero(dark), band_px = int(values.size());
  const double share = double(dark_px) / band_px;
  if (share < o.min_share || share > o.max_share) return {};
  const double contrast = cv::mean(gray, band & ~dark)[0] - cv::mean(gray, dark)[0];
  if (contrast < o.min_contrast) return {};

  // Near the brow's landmark line only (a brow is about a fifth as thick as it is wide): a strand of
  // hair or the eyelid's crease further off stays out. Then cleaned, and the outline rounded, so that
  // neither the band's edge nor that reach leaves a straight cut.
  const cv::Rect frame = cv::boundingRect(line);
  const int reach = std::max(2, int(std::lround(o.max_reach * frame.width)));
  cv::Mat near = cv::Mat::zeros(band.size(), CV_8UC1);
  cv::polylines(near, std::vector<std::vector<cv::Point>>{line}, false, cv::Scalar(255), 2 * reach + 1);
  dark &= near;
  cv::morphologyEx(dark, dark, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  cv::morphologyEx(dark, dark, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  cv::Mat soft;
  dark.convertTo(soft, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(soft, soft, {0, 0}, o.edge_sigma_px);
  dark = soft > 0.5f;

  // Only what touches the landmark line itself.
  cv::Mat along = cv::Mat::zeros(band.size(), CV_8UC1);
  cv::polylines(along, std::vector<std::vector<cv::Point>>{line}, false, cv::Scalar(255), 3);
  cv::Mat labels;
  const int n = cv::connectedComponents(dark, labels, 8, CV_32S);
  std::vector<char> keep(std::size_t(n), 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    const uchar* a = along.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (l[x] > 0 && a[x]) keep[std::size_t(l[x])] = 1;
  }
  cv::Mat out = cv::Mat::zeros(band.size(), CV_8UC1);
  for (int y = 0; y < labels.rows; ++y) {
    const int* l = labels.ptr<int>(y);
    uchar* o_row = out.ptr<uchar>(y);
    for (int x = 0; x < labels.cols; ++x)
      if (l[x] > 0 && keep[std::size_t(l[x])]) o_row[x] = 255;
  }
  if (cv::countNonZero(out) < o.min_share * band_px) return {};
  return out;
}

}  // namespace

std::array<std::optional<LocalSketch>, 2> photo_brows(const cv::Mat& aligned_bgr, const cv::Mat& classes,
                                                      const FaceLandmarks& lm, const PhotoBrowOptions& options) {
  std::array<std::optional<LocalSketch>, 2> brows;
  if (aligned_bgr.empty() || classes.size() != aligned_bgr.size()) return brows;
  cv::Mat gray;
  if (aligned_bgr.channels() == 3)
    cv::cvtColor(aligned_bgr, gray, cv::COLOR_BGR2GRAY);
  else
    gray = aligned_bgr;
  const std::array<int, 2> cls = {kFirstBrow, kSecondBrow}, first_point = {17, 22};
  for (std::size_t i = 0; i < 2; ++i) {
    const cv::Mat band = class_mask(classes, {cls[i]});
    const cv::Rect box = cv::boundingRect(band);
    if (box.area() == 0) continue;
    std::vector<cv::Point> line;
    for (int k = 0; k < 5; ++k) {
      const cv::Point2d& p = lm.points[std::size_t(first_point[i] + k)];
      line.emplace_back(int(std::lround(p.x)) - box.x, int(std::lround(p.y)) - box.y);
    }
    const cv::Mat mask = brow_mask(gray(box), band(box), line, options);
    if (mask.empty()) continue;
    LocalSketch s;
    s.region = box;
    s.sketch = cv::Mat(box.size(), CV_8UC1, cv::Scalar(255));
    s.sketch.setTo(0, mask);
    s.filled = true;
    brows[i] = std::move(s);
  }
  return brows;
}

}  // namespace aisketch
