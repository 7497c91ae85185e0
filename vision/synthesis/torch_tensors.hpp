// Conversions between libtorch tensors, safetensors records and OpenCV images, shared by the
// synthesis networks and their trainers (libtorch-only header, never included outside synthesis/).
#pragma once

#include <map>
#include <string>

#include <opencv2/core.hpp>
#include <torch/torch.h>

#include "vision/safetensors_reader.hpp"

namespace aisketch::torch_io {

torch::Tensor to_tensor(const TensorData& t);
TensorData to_data(const torch::Tensor& t);
// 8-bit BGR or gray image → 1×3×H×W RGB float in [0, 1] (gray is repeated on the three channels).
torch::Tensor image_tensor(const cv::Mat& image);
// 8-bit gray image → 1×1×H×W float in [0, 1].
torch::Tensor gray_tensor(const cv::Mat& gray);
// 1×C×H×W in [0, 1] → CV_8UC1 (the mean over channels), clamped.
cv::Mat to_gray_image(const torch::Tensor& t);

// The named parameters and buffers of a module as safetensors records, and back (checking names and shapes).
std::map<std::string, TensorData> module_tensors(const torch::nn::Module& m);
void load_module_tensors(torch::nn::Module& m, const SafetensorsFile& f, const std::string& what);

}  // namespace aisketch::torch_io
