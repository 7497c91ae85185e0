// An image encoded in memory as a file of the given extension (".png", ".jpg", …), for tests that
// write files byte by byte (truncated, patched, mislabelled).
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace aisketch::testing {

inline std::string encode(const cv::Mat& img, const std::string& ext) {
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(ext, img, buf));
  return std::string(buf.begin(), buf.end());
}

}  // namespace aisketch::testing
