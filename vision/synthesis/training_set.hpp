// Training images for the synthesis networks: content photos run through the vision front-end
// (aligned, with their M′ mask), artists' sketches of some of them carried into the same aligned
// frame (paired supervision), and binarized style sketches. The front-end's results are cached as
// PNGs so a resumed run does not redo them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/portrait_pipeline.hpp"
#include "vision/style_sketch.hpp"

namespace aisketch {

struct ContentSample {
  std::string source;
  cv::Mat portrait;  // CV_8UC3, aligned, what synthesis sees
  cv::Mat mask;      // CV_8UC1 M′ (255 where ink is discouraged)
  cv::Mat target;    // CV_8UC1 the artist's sketch in the aligned frame (0 ink, 255 paper); empty when unpaired
};

using ProgressFn = std::function<void(std::size_t done, std::size_t total)>;

// Photos without a usable face are left out (reported through `skipped`). Cached under cache_dir.
// `background` is the front-end's background mode (the unpaired content learns on white).
std::vector<ContentSample> prepare_content(const std::vector<std::filesystem::path>& photos,
                                           const std::filesystem::path& cache_dir, const ProgressFn& progress = {},
                                           std::vector<std::string>* skipped = nullptr,
                                           BackgroundMode background = BackgroundMode::remove);

// (photo, artist's sketch of that photo) pairs, the sketch framed as the photo (any size of the
// same aspect): the photo through the front-end as `draw` runs it (background automatic), the
// sketch resized onto the photo and warped by the same alignment, binarized at 0.5.
std::vector<ContentSample> prepare_pairs(
    const std::vector<std::pair<std::filesystem::path, std::filesystem::path>>& pairs,
    const std::filesystem::path& cache_dir, const ProgressFn& progress = {},
    std::vector<std::string>* skipped = nullptr);

// The sketch (framed as the photo) carried into the aligned frame: resized to photo_size, warped
// by to_aligned onto aligned_size with paper around it, binarized at 0.5.
cv::Mat align_sketch(const cv::Mat& gray_sketch, cv::Size photo_size, const cv::Matx23d& to_aligned,
                     cv::Size aligned_size);

}  // namespace aisketch
