// Training images for the synthesis networks: content photos run through the vision front-end
// (aligned, background white, with their M′ mask) and binarized style sketches, cached as PNGs so
// a resumed run does not redo the front-end.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

struct ContentSample {
  std::string source;
  cv::Mat portrait;  // CV_8UC3, aligned, background white
  cv::Mat mask;      // CV_8UC1 M′ (255 where ink is discouraged)
};

// Photos without a usable face are left out (reported through `skipped`). Cached under cache_dir.
std::vector<ContentSample> prepare_content(const std::vector<std::filesystem::path>& photos, const std::filesystem::path& cache_dir,
                                           const std::function<void(std::size_t done, std::size_t total)>& progress = {},
                                           std::vector<std::string>* skipped = nullptr);

// Gray sketch binarized at 0.5 (the paper's threshold), scaled down so its longer side is at most
// max_side. Throws InputError for unreadable, tiny or blank images (naming the file).
cv::Mat load_style_sketch(const std::filesystem::path& path, int max_side = 680);

}  // namespace aisketch
