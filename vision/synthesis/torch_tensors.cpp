#include "vision/synthesis/torch_tensors.hpp"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"

namespace aisketch::torch_io {

torch::Tensor to_tensor(const TensorData& t) {
  return torch::from_blob(const_cast<float*>(t.values.data()), t.shape, torch::kFloat32).clone();
}

TensorData to_data(const torch::Tensor& t) {
  const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  TensorData d;
  d.shape.assign(c.sizes().begin(), c.sizes().end());
  d.values.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  return d;
}

torch::Tensor image_tensor(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("expected a non-empty 8-bit gray or BGR image");
  cv::Mat rgb;
  if (image.channels() == 1)
    cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  else
    cv::cvtColor(image, rgb, cv::COLOR_BGR2RGB);
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3, 1.0 / 255.0);
  return torch::from_blob(f.data, {1, f.rows, f.cols, 3}, torch::kFloat32).permute({0, 3, 1, 2}).contiguous();
}

torch::Tensor gray_tensor(const cv::Mat& gray) {
  if (gray.empty() || gray.type() != CV_8UC1) throw std::invalid_argument("expected a non-empty 8-bit gray image");
  cv::Mat f;
  gray.convertTo(f, CV_32F, 1.0 / 255.0);
  return torch::from_blob(f.data, {1, 1, f.rows, f.cols}, torch::kFloat32).clone();
}

cv::Mat to_gray_image(const torch::Tensor& t) {
  const torch::Tensor g = (t.detach().mean(1).squeeze(0).clamp(0, 1) * 255.0).round().to(torch::kUInt8).contiguous();
  cv::Mat out(int(g.size(0)), int(g.size(1)), CV_8UC1);
  std::memcpy(out.data, g.data_ptr<uint8_t>(), std::size_t(g.numel()));
  return out;
}

std::map<std::string, TensorData> module_tensors(const torch::nn::Module& m) {
  std::map<std::string, TensorData> out;
  for (const auto& p : m.named_parameters()) out[p.key()] = to_data(p.value());
  for (const auto& b : m.named_buffers()) out[b.key()] = to_data(b.value());
  return out;
}

void load_module_tensors(torch::nn::Module& m, const SafetensorsFile& f, const std::string& what) {
  torch::NoGradGuard no_grad;
  auto assign = [&](const std::string& name, torch::Tensor& dst) {
    if (!f.tensors.count(name)) throw InputError(what + ": tensor '" + name + "' is missing");
    const TensorData& src = f.at(name);
    if (std::vector<int64_t>(dst.sizes().begin(), dst.sizes().end()) != src.shape)
      throw InputError(what + ": tensor '" + name + "' has shape " + c10::str(c10::IntArrayRef(src.shape)) +
                       ", the network needs " + c10::str(dst.sizes()));
    dst.copy_(to_tensor(src));
  };
  for (auto& p : m.named_parameters()) assign(p.key(), p.value());
  for (auto& b : m.named_buffers()) assign(b.key(), b.value());
}

}  // namespace aisketch::torch_io
