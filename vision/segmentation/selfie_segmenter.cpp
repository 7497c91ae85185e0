#include "vision/segmentation/selfie_segmenter.hpp"

#include <filesystem>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "core/named_enum.hpp"

namespace aisketch {

const std::vector<std::string>& person_segmentation_names() {
  static const std::vector<std::string> names = {"learned", "grabcut"};
  return names;
}

PersonSegmentation parse_person_segmentation(const std::string& name) {
  return parse_named<PersonSegmentation, InputError>(name, person_segmentation_names(), "--segmentation");
}

const std::string& person_segmentation_name(PersonSegmentation s) {
  return person_segmentation_names()[std::size_t(s)];
}

std::unique_ptr<SelfieSegmenter> SelfieSegmenter::load(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw InputError("segmentation model '" + path + "' is not a file");
  tflite::Interpreter net(tflite::read_tflite_file(path), path);
  const auto in = net.input_shape(), out = net.output_shape();
  if (in[2] != 3 || out[2] != 1 || in[0] != out[0] || in[1] != out[1])
    throw InputError(path + ": not a person segmentation network (one RGB image in, one mask of its size out)");
  return std::unique_ptr<SelfieSegmenter>(new SelfieSegmenter(std::move(net)));
}

cv::Mat SelfieSegmenter::person_probability(const cv::Mat& bgr) const {
  CV_Assert(bgr.type() == CV_8UC3 && !bgr.empty());
  const auto in = net_.input_shape();
  cv::Mat small, rgb;
  cv::resize(bgr, small, cv::Size(in[1], in[0]), 0, 0, cv::INTER_AREA);
  cv::cvtColor(small, rgb, cv::COLOR_BGR2RGB);
  tflite::Blob x(in[0], in[1], 3);
  for (int y = 0; y < in[0]; ++y)
    for (int c = 0; c < in[1]; ++c) {
      const cv::Vec3b p = rgb.at<cv::Vec3b>(y, c);
      for (int k = 0; k < 3; ++k) x.at(y, c, k) = p[k] / 255.0f;
    }
  const tflite::Blob out = net_.run(x);
  cv::Mat prob(out.h, out.w, CV_32FC1);
  for (int y = 0; y < out.h; ++y)
    for (int c = 0; c < out.w; ++c) prob.at<float>(y, c) = std::clamp(out.at(y, c, 0), 0.0f, 1.0f);
  cv::Mat full;
  cv::resize(prob, full, bgr.size(), 0, 0, cv::INTER_LINEAR);
  return full;
}

cv::Mat SelfieSegmenter::person_mask(const cv::Mat& bgr, double threshold) const {
  return person_probability(bgr) >= threshold;
}

}  // namespace aisketch
