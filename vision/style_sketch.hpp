// A style sketch read from a file: the drawing whose relu4_1 moments become an AdaIN style (an artist's
// line drawing, white paper and dark lines). Read the same way by training and by both runtimes.
#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

namespace aisketch {

// Gray sketch binarized at 0.5 (the paper's threshold), scaled down so its longer side is at most
// max_side px. Throws InputError for unreadable, tiny (< 32 px), blank or almost all-ink images,
// naming the file.
cv::Mat load_style_sketch(const std::filesystem::path& path, int max_side = 680);

}  // namespace aisketch
