#include "vision/synthesis/brow_synthesizer.hpp"

#include <mutex>

#include <opencv2/imgproc.hpp>

#include "vision/synthesis/brow_model_file.hpp"
#include "vision/synthesis/brow_patches.hpp"

namespace aisketch {

struct BrowSynthesizer::Impl {
  explicit Impl(BrowModelFile m) : model(std::move(m)) {}
  BrowModelFile model;
  mutable std::mutex mutex;
};

BrowSynthesizer::BrowSynthesizer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BrowSynthesizer::~BrowSynthesizer() = default;

std::unique_ptr<BrowSynthesizer> BrowSynthesizer::load(const std::string& path) {
  return std::unique_ptr<BrowSynthesizer>(new BrowSynthesizer(std::make_unique<Impl>(load_brow_model(path))));
}

std::array<std::optional<LocalSketch>, 2> BrowSynthesizer::sketch_brows(const cv::Mat& aligned,
                                                                        const FaceLandmarks& lm) const {
  std::array<std::optional<LocalSketch>, 2> out;
  const int side = impl_->model.patch;
  for (int brow = 0; brow < 2; ++brow) {
    const cv::Rect box = brow_box(lm, brow);
    if ((box & cv::Rect(0, 0, aligned.cols, aligned.rows)).area() < box.area() / 2)
      continue;  // mostly outside the picture
    cv::Mat in = normalize_photo_patch(cut_patch(aligned, box, side));
    torch::Tensor result;
    {
      torch::NoGradGuard no_grad;
      std::lock_guard lock(impl_->mutex);
      result = impl_->model.generator->forward(torch::from_blob(in.ptr<float>(), {1, 1, side, side}, torch::kFloat32))
                   .contiguous();
    }
    cv::Mat f(side, side, CV_32F, result.data_ptr<float>()), gray, scaled;
    f.convertTo(gray, CV_8U, 127.5, 127.5);
    cv::resize(gray, scaled, box.size(), 0, 0, cv::INTER_LINEAR);
    out[std::size_t(brow)] = LocalSketch{box, scaled};
  }
  return out;
}

}  // namespace aisketch
