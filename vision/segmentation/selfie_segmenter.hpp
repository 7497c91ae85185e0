// A learned person segmentation: MediaPipe's selfie segmentation network (a 256 × 256 MobileNetV3-
// style encoder-decoder, Apache-2.0, data/models/selfie_segmentation.tflite; model card in
// data/models/README.md) run by this project's own TFLite interpreter (vision/segmentation/). The
// photo is squeezed to 256 × 256 RGB in [0, 1] (no letterboxing, as MediaPipe feeds it), the net's
// sigmoid output is the probability that a pixel shows the person (hair and clothes included), and
// it is resized back to the photo bilinearly. 59 M multiply-adds a photo.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/segmentation/tflite_interpreter.hpp"

namespace aisketch {

// Where the portrait's person silhouette comes from: this network, or GrabCut seeded by the
// landmarks (vision/landmark_parser.hpp).
enum class PersonSegmentation { Learned, GrabCut };
const std::vector<std::string>& person_segmentation_names();            // "learned", "grabcut"
PersonSegmentation parse_person_segmentation(const std::string& name);  // InputError naming --segmentation
const std::string& person_segmentation_name(PersonSegmentation s);

class SelfieSegmenter {
 public:
  // Throws InputError naming the file when it is missing, not a TFLite model, or not a network
  // with one 256 × 256 × 3 input and one one-channel output of the same size.
  static std::unique_ptr<SelfieSegmenter> load(const std::string& path);

  // CV_32FC1 of the photo's size, in [0, 1]. bgr: CV_8UC3.
  cv::Mat person_probability(const cv::Mat& bgr) const;
  // CV_8UC1 0/255: probability ≥ threshold.
  cv::Mat person_mask(const cv::Mat& bgr, double threshold = 0.5) const;

 private:
  explicit SelfieSegmenter(tflite::Interpreter net) : net_(std::move(net)) {}
  tflite::Interpreter net_;
};

}  // namespace aisketch
