#include "vision/synthesis/adain_synthesizer.hpp"

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "core/input_error.hpp"
#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/adain_model_file.hpp"
#include "vision/synthesis/torch_tensors.hpp"
#include "vision/synthesis/style_moments.hpp"
#include "vision/synthesis/vgg_network.hpp"
#include "vision/synthesis_frame.hpp"

namespace aisketch {

struct AdainSynthesizer::Impl {
  Impl(VggNetwork e, AdainModelFile m, double s) : encoder(std::move(e)), model(std::move(m)), scale(s) {}
  VggNetwork encoder;
  AdainModelFile model;
  double scale;
  std::vector<std::pair<std::string, Moments>> styles;
  mutable std::mutex mutex;  // libtorch modules are not safe to run from two threads at once
};

AdainSynthesizer::AdainSynthesizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
AdainSynthesizer::~AdainSynthesizer() = default;

std::unique_ptr<AdainSynthesizer> AdainSynthesizer::load(const AdainSynthesizerOptions& o) {
  check_synthesis_scale(o.scale);
  if (o.threads > 0) torch::set_num_threads(o.threads);
  auto impl = std::make_unique<Impl>(VggNetwork::load(o.encoder_path), load_adain_model(o.model_path), o.scale);
  if (impl->encoder.widths()[3] != impl->model.decoder->widths()[3] ||
      impl->encoder.widths()[0] != impl->model.decoder->widths()[0])
    throw InputError("'" + o.model_path + "' was trained for an encoder of another width than '" + o.encoder_path +
                     "'");
  std::unique_ptr<AdainSynthesizer> s(new AdainSynthesizer(std::move(impl)));
  if (o.style_images.empty() && o.model_styles) s->impl_->styles = s->impl_->model.styles;
  for (const std::string& p : o.style_images) s->add_style(p);
  return s;
}

int AdainSynthesizer::add_style(const std::string& path) {
  return add_style(std::filesystem::path(path).stem().string(), {path});
}

int AdainSynthesizer::add_style(const std::string& name, const std::vector<std::string>& sketches) {
  const Moments m = style_moments(impl_->encoder, {sketches.begin(), sketches.end()}, name);
  std::lock_guard lock(impl_->mutex);
  impl_->styles.emplace_back(name, m);
  return int(impl_->styles.size()) - 1;
}

int AdainSynthesizer::style_count() const { return int(impl_->styles.size()); }

std::string AdainSynthesizer::style_name(int style) const {
  if (style < 0 || style >= style_count()) throw std::out_of_range("no such style");
  return impl_->styles[std::size_t(style)].first;
}

cv::Mat AdainSynthesizer::synthesize(const cv::Mat& bgr, int style) const {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("AdainSynthesizer expects a non-empty 8-bit BGR image");
  if (style < 0 || style >= style_count()) throw std::out_of_range("no such style");
  return synthesize_in_frame(bgr, impl_->scale, [&](const cv::Mat& padded) {
    torch::NoGradGuard no_grad;
    std::lock_guard lock(impl_->mutex);
    const torch::Tensor t =
        adain(impl_->encoder.relu4_1(torch_io::image_tensor(padded)), impl_->styles[std::size_t(style)].second);
    return torch_io::to_gray_image(impl_->model.decoder->forward(t));
  });
}

}  // namespace aisketch
