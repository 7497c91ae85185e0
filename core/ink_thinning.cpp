#include "core/ink_thinning.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace aisketch {

namespace {

// Whether the centre pixel goes in sub-iteration 0 or 1, by its 8 neighbours as bits:
// bit 0 = north (p2), then clockwise: 1 = north-east (p3), 2 = east (p4), 3 = south-east (p5),
// 4 = south (p6), 5 = south-west (p7), 6 = west (p8), 7 = north-west (p9).
using Table = std::array<std::array<uint8_t, 256>, 2>;

Table deletion_table() {
  Table t{};
  for (int n = 0; n < 256; ++n) {
    const int p2 = n & 1, p3 = (n >> 1) & 1, p4 = (n >> 2) & 1, p5 = (n >> 3) & 1, p6 = (n >> 4) & 1, p7 = (n >> 5) & 1,
              p8 = (n >> 6) & 1, p9 = (n >> 7) & 1;
    // C: the 8-connected components of ink around the pixel; N: its neighbour count in pairs.
    const int c = ((1 - p2) & (p3 | p4)) + ((1 - p4) & (p5 | p6)) + ((1 - p6) & (p7 | p8)) + ((1 - p8) & (p9 | p2));
    const int n1 = (p9 | p2) + (p3 | p4) + (p5 | p6) + (p7 | p8);
    const int n2 = (p2 | p3) + (p4 | p5) + (p6 | p7) + (p8 | p9);
    const int nn = n1 < n2 ? n1 : n2;
    for (int iter = 0; iter < 2; ++iter) {
      const int m = iter == 0 ? ((p6 | p7 | (1 - p9)) & p8) : ((p2 | p3 | (1 - p5)) & p4);
      t[std::size_t(iter)][std::size_t(n)] = c == 1 && nn >= 2 && nn <= 3 && m == 0;
    }
  }
  return t;
}

}  // namespace

cv::Mat thin_ink(const cv::Mat& ink_mask) {
  CV_Assert(ink_mask.type() == CV_8UC1);
  static const Table table = deletion_table();
  cv::Mat img = ink_mask >= 128;  // 0/255, ink where OpenCV's division by 255 rounds to 1
  img /= 255;
  const int rows = img.rows, cols = img.cols;
  std::vector<cv::Point> doomed;
  for (bool changed = true; changed;) {
    changed = false;
    for (int iter = 0; iter < 2; ++iter) {
      doomed.clear();
      for (int y = 1; y + 1 < rows; ++y) {
        const uint8_t* up = img.ptr<uint8_t>(y - 1);
        const uint8_t* row = img.ptr<uint8_t>(y);
        const uint8_t* down = img.ptr<uint8_t>(y + 1);
        for (int x = 1; x + 1 < cols; ++x) {
          if (!row[x]) continue;
          const int n = up[x] | (up[x + 1] << 1) | (row[x + 1] << 2) | (down[x + 1] << 3) | (down[x] << 4) |
                        (down[x - 1] << 5) | (row[x - 1] << 6) | (up[x - 1] << 7);
          if (table[std::size_t(iter)][std::size_t(n)]) doomed.emplace_back(x, y);
        }
      }
      for (const cv::Point& p : doomed) img.at<uint8_t>(p) = 0;
      changed = changed || !doomed.empty();
    }
  }
  img *= 255;
  return img;
}

}  // namespace aisketch
