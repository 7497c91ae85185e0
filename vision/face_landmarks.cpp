#include "vision/face_landmarks.hpp"

#include <filesystem>
#include <future>
#include <mutex>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>
#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/dlib_model_cache.hpp"

namespace aisketch {

namespace {

cv::Point2d mean_of(const std::array<cv::Point2d, 68>& p, int first, int last) {
  cv::Point2d s(0, 0);
  for (int i = first; i <= last; ++i) s += p[std::size_t(i)];
  return s * (1.0 / (last - first + 1));
}

cv::Point2d apply(const cv::Matx23d& m, const cv::Point2d& p) {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2)};
}

}  // namespace

cv::Point2d FaceLandmarks::first_eye() const { return mean_of(points, 36, 41); }
cv::Point2d FaceLandmarks::second_eye() const { return mean_of(points, 42, 47); }

FaceLandmarks FaceLandmarks::transformed(const cv::Matx23d& m) const {
  FaceLandmarks out;
  for (std::size_t i = 0; i < points.size(); ++i) out.points[i] = apply(m, points[i]);
  const cv::Point2d a = apply(m, box.tl()), b = apply(m, box.br());
  out.box = cv::Rect2d(cv::Point2d(std::min(a.x, b.x), std::min(a.y, b.y)),
                       cv::Point2d(std::max(a.x, b.x), std::max(a.y, b.y)));
  return out;
}

struct FaceLandmarker::Impl {
  FaceDetectorOptions options;
  std::shared_future<std::shared_ptr<dlib::frontal_face_detector>> detector;
  std::shared_future<std::shared_ptr<dlib::shape_predictor>> predictor;
  mutable std::mutex mutex;  // dlib's detector keeps scratch state
};

FaceLandmarker::FaceLandmarker(FaceDetectorOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  const std::string path = options.shape_predictor_path;
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError("the 68-landmark model '" + path +
                     "' is missing (Debian package libdlib-data, or set --landmarks-model)");
  }
  const std::string cache = options.model_cache_dir;
  impl_->predictor = std::async(std::launch::async, [path, cache] {
                       return std::make_shared<dlib::shape_predictor>(load_shape_predictor(path, cache));
                     }).share();
  impl_->detector = std::async(std::launch::async, [cache] {
                      return std::make_shared<dlib::frontal_face_detector>(load_face_detector(cache));
                    }).share();
}

FaceLandmarker::FaceLandmarker(FaceLandmarker&&) noexcept = default;
FaceLandmarker& FaceLandmarker::operator=(FaceLandmarker&&) noexcept = default;
FaceLandmarker::~FaceLandmarker() {
  if (!impl_) return;
  if (impl_->detector.valid()) impl_->detector.wait();
  if (impl_->predictor.valid()) impl_->predictor.wait();
}

std::optional<FaceLandmarks> FaceLandmarker::detect(const cv::Mat& image) const {
  if (image.empty()) return std::nullopt;
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else
    gray = image;

  // The HOG window is 80 px: shrink large photos for speed, enlarge small ones so 64 px faces are found.
  const int side = std::max(gray.cols, gray.rows);
  double scale = 1.0;
  if (side > impl_->options.detect_max_side)
    scale = double(impl_->options.detect_max_side) / side;
  else if (side < impl_->options.detect_max_side / 2)
    scale = std::min(2.0, double(impl_->options.detect_max_side) / side);
  cv::Mat small;
  if (scale != 1.0)
    cv::resize(gray, small, {}, scale, scale, scale < 1.0 ? cv::INTER_AREA : cv::INTER_LINEAR);
  else
    small = gray;
  small = small.isContinuous() ? small : small.clone();

  std::vector<dlib::rect_detection> faces;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    (*impl_->detector.get())(dlib::cv_image<unsigned char>(small), faces);
  }
  // The sitter is the most confident of the large detections: a badge or a printed face beside
  // them can be as large as their face, never as sure a face.
  unsigned long largest = 0;
  for (const auto& f : faces) largest = std::max(largest, f.rect.area());
  const dlib::rectangle* best = nullptr;
  double best_confidence = 0.0;
  for (const auto& f : faces) {
    if (2 * f.rect.area() < largest) continue;
    if (!best || f.detection_confidence > best_confidence) best = &f.rect, best_confidence = f.detection_confidence;
  }
  if (!best || double(best->width()) / scale < impl_->options.min_face_px) return std::nullopt;

  auto unscale = [scale](long v) { return long(std::lround(double(v) / scale)); };
  const dlib::rectangle box(unscale(best->left()), unscale(best->top()), unscale(best->right()),
                            unscale(best->bottom()));
  cv::Mat full = gray.isContinuous() ? gray : gray.clone();
  const auto predictor = impl_->predictor.get();
  const dlib::full_object_detection shape = (*predictor)(dlib::cv_image<unsigned char>(full), box);
  FaceLandmarks lm;
  lm.box = cv::Rect2d(double(box.left()), double(box.top()), double(box.width()), double(box.height()));
  for (unsigned i = 0; i < 68; ++i) lm.points[i] = cv::Point2d(double(shape.part(i).x()), double(shape.part(i).y()));
  return lm;
}

}  // namespace aisketch

namespace aisketch {

cv::Point2d locate_pupil(const cv::Mat& image, const FaceLandmarks& lm, int first) {
  const auto& p = lm.points;
  const cv::Point2d centre = mean_of(p, first, first + 5);
  std::vector<cv::Point> poly;
  for (int k = 0; k < 6; ++k)
    poly.emplace_back(int(std::lround(p[std::size_t(first + k)].x)), int(std::lround(p[std::size_t(first + k)].y)));
  const double width = cv::norm(p[std::size_t(first + 3)] - p[std::size_t(first)]);
  const cv::Rect box = cv::boundingRect(poly) & cv::Rect(0, 0, image.cols, image.rows);
  if (width < 6 || box.width < 4 || box.height < 2) return centre;
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image(box), gray, cv::COLOR_BGR2GRAY);
  else
    gray = image(box).clone();
  cv::GaussianBlur(gray, gray, {0, 0}, std::max(0.8, width / 30.0));
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8UC1);
  for (auto& q : poly) q -= box.tl();
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255));
  std::vector<uchar> values;
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      if (mask.at<uchar>(y, x)) values.push_back(gray.at<uchar>(y, x));
    }
  }
  if (values.size() < 8) return centre;
  std::nth_element(values.begin(), values.begin() + long(values.size() / 4), values.end());
  const double cut = values[values.size() / 4];
  double sw = 0, sy = 0;
  for (int y = 0; y < gray.rows; ++y) {
    for (int x = 0; x < gray.cols; ++x) {
      const double w = mask.at<uchar>(y, x) ? std::max(0.0, cut + 1 - gray.at<uchar>(y, x)) : 0.0;
      sw += w, sy += w * y;
    }
  }
  if (sw <= 0) return centre;
  // Eyelashes and corner shadows pull the dark centroid sideways, so only its height is used: the
  // contour is balanced across the eye but sits low, below the pupil.
  const cv::Point2d pupil(centre.x, box.y + sy / sw);
  return std::abs(pupil.y - centre.y) < 0.2 * width ? pupil : centre;
}

}  // namespace aisketch
