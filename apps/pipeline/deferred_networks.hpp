// The networks as the portrait pipeline's synthesizer and brow sketcher, loaded on a background thread
// (the synthesis module, then the weights) while the pipeline detects, aligns and parses the face: the
// first call that needs pixels from them waits for the load, and rethrows its error if it failed.
// The load starts with start() (or that first call): start it after the face models' loader threads
// exist, since dlopen holds the loader's lock that a new thread may need (a measurable wait).
#pragma once

#include <functional>
#include <future>
#include <memory>
#include <mutex>

#include "vision/brow_sketcher.hpp"
#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

class DeferredSynthesizer : public SketchSynthesizer {
 public:
  // `name` and `runtime` are known before the load (the pipeline reports them); `load` runs on its own thread.
  DeferredSynthesizer(std::string name, std::string runtime, std::function<std::unique_ptr<SketchSynthesizer>()> load);
  void start() const;
  ~DeferredSynthesizer() override;
  std::string name() const override { return name_; }
  std::string runtime() const override { return runtime_; }
  int style_count() const override { return get().style_count(); }
  std::string style_name(int style) const override { return get().style_name(style); }
  cv::Mat synthesize(const cv::Mat& bgr, int style) const override { return get().synthesize(bgr, style); }

 private:
  const SketchSynthesizer& get() const;
  std::string name_, runtime_;
  std::function<std::unique_ptr<SketchSynthesizer>()> load_;
  mutable std::once_flag started_;
  mutable std::shared_future<std::shared_ptr<SketchSynthesizer>> loaded_;
};

class DeferredBrowSketcher : public BrowSketcher {
 public:
  explicit DeferredBrowSketcher(std::function<std::unique_ptr<BrowSketcher>()> load);
  ~DeferredBrowSketcher() override;
  void start() const;
  std::array<std::optional<LocalSketch>, 2> sketch_brows(const cv::Mat& aligned_bgr,
                                                         const FaceLandmarks& aligned_landmarks) const override;

 private:
  std::function<std::unique_ptr<BrowSketcher>()> load_;
  mutable std::once_flag started_;
  mutable std::shared_future<std::shared_ptr<BrowSketcher>> loaded_;
};

}  // namespace aisketch
