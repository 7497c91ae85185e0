#include "apps/station/portrait_queue.hpp"

#include <iostream>
#include <stdexcept>

namespace aisketch {

PortraitQueue::PortraitQueue(const PortraitFlags& flags) : thread_([this, flags] { serve(flags); }) {}

PortraitQueue::~PortraitQueue() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

PortraitResult PortraitQueue::run(const cv::Mat& photo) {
  std::packaged_task<PortraitResult()> task([this, photo] {
    if (!pipeline_) throw std::runtime_error("the station cannot synthesize: " + setup_error_);
    return pipeline_->run(photo);
  });
  std::future<PortraitResult> done = task.get_future();
  {
    std::lock_guard lock(mutex_);
    if (stop_) throw std::runtime_error("the station is stopping");
    tasks_.push_back(std::move(task));
  }
  cv_.notify_one();
  return done.get();
}

void PortraitQueue::serve(PortraitFlags flags) {
  try {
    pipeline_ = make_portrait_pipeline(flags);
  } catch (const std::exception& e) {
    setup_error_ = e.what();
    std::cerr << "error: the station's portrait pipeline cannot start: " << setup_error_ << std::endl;
  }
  for (;;) {
    std::packaged_task<PortraitResult()> task;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
      if (tasks_.empty()) return;  // stopping, nothing left
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    task();
  }
}

}  // namespace aisketch
