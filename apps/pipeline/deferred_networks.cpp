#include "apps/pipeline/deferred_networks.hpp"

namespace aisketch {

namespace {

template <typename T>
void launch(std::once_flag& once, std::shared_future<std::shared_ptr<T>>& loaded,
            const std::function<std::unique_ptr<T>()>& load) {
  std::call_once(once, [&] {
    loaded = std::async(std::launch::async, [&load]() -> std::shared_ptr<T> { return load(); }).share();
  });
}

// Waits for a load that nobody asked for, so its thread never outlives what it uses; its error, if
// any, was never going to be seen.
template <typename T>
void settle(const std::shared_future<T>& f) {
  if (f.valid()) f.wait();
}

}  // namespace

DeferredSynthesizer::DeferredSynthesizer(std::string name, std::string runtime,
                                         std::function<std::unique_ptr<SketchSynthesizer>()> load)
    : name_(std::move(name)), runtime_(std::move(runtime)), load_(std::move(load)) {}

DeferredSynthesizer::~DeferredSynthesizer() { settle(loaded_); }

void DeferredSynthesizer::start() const { launch(started_, loaded_, load_); }

const SketchSynthesizer& DeferredSynthesizer::get() const {
  start();
  return *loaded_.get();
}

DeferredBrowSketcher::DeferredBrowSketcher(std::function<std::unique_ptr<BrowSketcher>()> load)
    : load_(std::move(load)) {}

DeferredBrowSketcher::~DeferredBrowSketcher() { settle(loaded_); }

void DeferredBrowSketcher::start() const { launch(started_, loaded_, load_); }

std::array<std::optional<LocalSketch>, 2> DeferredBrowSketcher::sketch_brows(
    const cv::Mat& aligned_bgr, const FaceLandmarks& aligned_landmarks) const {
  start();
  return loaded_.get()->sketch_brows(aligned_bgr, aligned_landmarks);
}

}  // namespace aisketch
