#include "vision/dnn/dnn_adain_synthesizer.hpp"

#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/adain_model_data.hpp"
#include "vision/dnn/conv_chain.hpp"
#include "vision/style_sketch.hpp"
#include "vision/synthesis_frame.hpp"

namespace aisketch {

namespace {

struct LayerMoments {
  std::vector<double> mean, stddev;
};

LayerMoments blob_moments(const cv::Mat& x) {
  const int c = x.size[1];
  const std::size_t n = std::size_t(x.size[2]) * std::size_t(x.size[3]);
  LayerMoments m{std::vector<double>(std::size_t(c)), std::vector<double>(std::size_t(c))};
  for (int k = 0; k < c; ++k) {
    const float* p = x.ptr<float>(0, k);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += p[i];
    const double mean = sum / double(n);
    double sq = 0;
    for (std::size_t i = 0; i < n; ++i) sq += (p[i] - mean) * (p[i] - mean);
    m.mean[std::size_t(k)] = mean;
    m.stddev[std::size_t(k)] = std::sqrt(sq / double(n) + kMomentEps);
  }
  return m;
}

// Gray or BGR 8-bit → 1×3×H×W RGB in [0, 1], as torch_io::image_tensor makes it.
cv::Mat image_blob(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    throw std::invalid_argument("expected a non-empty 8-bit gray or BGR image");
  cv::Mat rgb;
  cv::cvtColor(image, rgb, image.channels() == 1 ? cv::COLOR_GRAY2RGB : cv::COLOR_BGR2RGB);
  const int sizes[4] = {1, 3, image.rows, image.cols};
  cv::Mat blob(4, sizes, CV_32F);
  std::vector<cv::Mat> planes;
  for (int k = 0; k < 3; ++k) planes.emplace_back(image.rows, image.cols, CV_32F, blob.ptr<float>(0, k));
  cv::Mat f;
  rgb.convertTo(f, CV_32FC3, 1.0 / 255.0);
  cv::split(f, planes);  // writes into the blob's three planes
  return blob;
}

// 1×3×H×W → CV_8UC1: the channels' mean, clamped to [0, 1], × 255, rounded (torch_io::to_gray_image).
cv::Mat gray_image(const cv::Mat& blob) {
  const int h = blob.size[2], w = blob.size[3];
  cv::Mat out(h, w, CV_8UC1);
  const float *r = blob.ptr<float>(0, 0), *g = blob.ptr<float>(0, 1), *b = blob.ptr<float>(0, 2);
  for (int i = 0; i < h * w; ++i) {
    const float v = std::min(1.0f, std::max(0.0f, (r[i] + g[i] + b[i]) / 3.0f)) * 255.0f;
    out.data[i] = cv::saturate_cast<uchar>(std::nearbyint(v));
  }
  return out;
}

// Adds safetensors layer `name` (its .weight and .bias) of the `part` network to the chain.
void add_layer(ConvChain& c, const SafetensorsFile& f, const std::string& what, const char* part,
               const std::string& name, ChainPad pad, bool relu) {
  const std::string layer = what + ": " + part + " layer '" + name + "'";
  if (!f.tensors.count(name + ".weight") || !f.tensors.count(name + ".bias"))
    throw InputError(layer + " is missing (" + name + ".weight and " + name + ".bias)");
  c.conv(f.at(name + ".weight"), f.at(name + ".bias"), pad, relu, layer);
}

ConvChain encoder_chain(const SafetensorsFile& f, const std::string& what) {
  ConvChain c;
  auto conv = [&](const char* name) {
    const bool colour = std::string(name) == "conv0";  // the 1×1 colour transform: no padding, no ReLU
    add_layer(c, f, what, "encoder", name, colour ? ChainPad::none : ChainPad::reflect, !colour);
  };
  conv("conv0");
  if (c.in_channels() != 3) throw InputError(what + ": conv0 must take 3 input channels");
  conv("conv11");
  conv("conv12");
  c.max_pool2();
  conv("conv21");
  conv("conv22");
  c.max_pool2();
  for (const char* n : {"conv31", "conv32", "conv33", "conv34"}) conv(n);
  c.max_pool2();
  conv("conv41");
  return c;
}

ConvChain decoder_chain(const SafetensorsFile& f, const std::string& what) {
  ConvChain c;
  auto conv = [&](const char* name, bool relu = true) {
    add_layer(c, f, what, "decoder", name, ChainPad::reflect, relu);
  };
  conv("conv41");
  c.upsample2();
  for (const char* n : {"conv34", "conv33", "conv32", "conv31"}) conv(n);
  c.upsample2();
  conv("conv22");
  conv("conv21");
  c.upsample2();
  conv("conv12");
  conv("conv11", false);
  if (c.out_channels() != 3) throw InputError(what + ": the decoder's conv11 must give 3 channels");
  return c;
}

}  // namespace

cv::Mat adain_blob(const cv::Mat& content, const std::vector<float>& style_mean, const std::vector<float>& style_std) {
  if (content.dims != 4 || content.size[0] != 1 || content.type() != CV_32F ||
      std::size_t(content.size[1]) != style_mean.size() || style_mean.size() != style_std.size())
    throw std::invalid_argument("adain_blob: a 1×C×H×W float blob and C style moments expected");
  const LayerMoments c = blob_moments(content);
  cv::Mat out(content.dims, content.size.p, CV_32F);
  const std::size_t n = std::size_t(content.size[2]) * std::size_t(content.size[3]);
  for (std::size_t k = 0; k < style_mean.size(); ++k) {
    const float* p = content.ptr<float>(0, int(k));
    float* q = out.ptr<float>(0, int(k));
    const double scale = double(style_std[k]) / c.stddev[k], shift = double(style_mean[k]) - c.mean[k] * scale;
    for (std::size_t i = 0; i < n; ++i) q[i] = float(p[i] * scale + shift);
  }
  return out;
}

struct DnnAdainSynthesizer::Impl {
  ConvChain encoder, decoder;
  double scale = 1.5;
  std::vector<std::pair<std::string, StyleMoments>> styles;
  mutable std::mutex mutex;  // the styles
};

DnnAdainSynthesizer::DnnAdainSynthesizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DnnAdainSynthesizer::~DnnAdainSynthesizer() = default;

std::unique_ptr<DnnAdainSynthesizer> DnnAdainSynthesizer::load(const AdainSynthesizerOptions& o) {
  check_synthesis_scale(o.scale);
  auto impl = std::make_unique<Impl>();
  impl->scale = o.scale;
  const SafetensorsFile encoder = read_safetensors(o.encoder_path);
  impl->encoder = encoder_chain(encoder, "'" + o.encoder_path + "'");
  AdainModelData model = read_adain_model(o.model_path);
  impl->decoder = decoder_chain(model.file, "'" + o.model_path + "'");
  // The widths the decoder was trained for at relu4_1 and relu1_1 (as the libtorch runtime checks).
  if (impl->encoder.out_channels() != model.widths[3] || encoder.at("conv11.weight").shape[0] != model.widths[0])
    throw InputError("'" + o.model_path + "' was trained for an encoder of another width than '" + o.encoder_path +
                     "'");
  std::unique_ptr<DnnAdainSynthesizer> s(new DnnAdainSynthesizer(std::move(impl)));
  if (o.style_images.empty() && o.model_styles) s->impl_->styles = std::move(model.styles);
  for (const std::string& p : o.style_images) s->add_style(p);
  return s;
}

int DnnAdainSynthesizer::style_count() const {
  std::lock_guard lock(impl_->mutex);
  return int(impl_->styles.size());
}

std::string DnnAdainSynthesizer::style_name(int style) const {
  std::lock_guard lock(impl_->mutex);
  if (style < 0 || style >= int(impl_->styles.size())) throw std::out_of_range("no such style");
  return impl_->styles[std::size_t(style)].first;
}

cv::Mat DnnAdainSynthesizer::relu4_1(const cv::Mat& image) const { return impl_->encoder.forward(image_blob(image)); }

cv::Mat DnnAdainSynthesizer::decode(const cv::Mat& features) const { return impl_->decoder.forward(features); }

int DnnAdainSynthesizer::add_style(const std::string& path) {
  return add_style(std::filesystem::path(path).stem().string(), {path});
}

int DnnAdainSynthesizer::add_style(const std::string& name, const std::vector<std::string>& sketches) {
  if (sketches.empty()) throw InputError("style '" + name + "' has no sketches");
  const auto c = std::size_t(impl_->encoder.out_channels());
  std::vector<double> mean(c, 0.0), sd(c, 0.0);
  for (const std::string& p : sketches) {
    const LayerMoments m = blob_moments(relu4_1(load_style_sketch(p)));
    for (std::size_t k = 0; k < c; ++k) mean[k] += m.mean[k], sd[k] += m.stddev[k];
  }
  StyleMoments s;
  for (std::size_t k = 0; k < c; ++k) {
    s.mean.push_back(float(mean[k] / double(sketches.size())));
    s.stddev.push_back(float(sd[k] / double(sketches.size())));
  }
  std::lock_guard lock(impl_->mutex);
  impl_->styles.emplace_back(name, std::move(s));
  return int(impl_->styles.size()) - 1;
}

cv::Mat DnnAdainSynthesizer::synthesize(const cv::Mat& bgr, int style) const {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("DnnAdainSynthesizer expects a non-empty 8-bit BGR image");
  StyleMoments moments;
  {
    std::lock_guard lock(impl_->mutex);
    if (style < 0 || style >= int(impl_->styles.size())) throw std::out_of_range("no such style");
    moments = impl_->styles[std::size_t(style)].second;
  }
  return synthesize_in_frame(bgr, impl_->scale, [&](const cv::Mat& padded) {
    return gray_image(decode(adain_blob(relu4_1(padded), moments.mean, moments.stddev)));
  });
}

}  // namespace aisketch
