// One portrait pipeline (detection, parsing, synthesis at the command line's scale) on a thread of its
// own, shared by every candidate worker. The workers' planning runs in parallel; portraits are made
// one at a time. One pipeline means the networks and their activations are held
// once, in one thread's heap, however many workers the station has: that is what lets the station
// synthesize at the same scale as `draw` within its memory bound.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "apps/pipeline/portrait_outputs.hpp"
#include "vision/portrait_pipeline.hpp"

namespace aisketch {

class PortraitQueue {
 public:
  // The pipeline is built on the queue's thread; a failure there is rethrown by every run.
  explicit PortraitQueue(const PortraitFlags& flags);
  ~PortraitQueue();
  PortraitQueue(const PortraitQueue&) = delete;
  PortraitQueue& operator=(const PortraitQueue&) = delete;

  // Blocks until the photo's portrait is made; rethrows what the pipeline threw.
  PortraitResult run(const cv::Mat& photo);

 private:
  void serve(PortraitFlags flags);
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::packaged_task<PortraitResult()>> tasks_;
  std::unique_ptr<PortraitPipeline> pipeline_;  // touched on the queue's thread only
  std::string setup_error_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace aisketch
