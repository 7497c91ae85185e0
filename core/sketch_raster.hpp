// A binary sketch and where its pixels lie on the paper (uniform scale, no rotation).
#pragma once

#include <opencv2/core.hpp>

#include "core/geometry.hpp"

namespace aisketch {

// Paper frame: origin at the drawing's top-left corner, u to the right, v down, millimetres.
struct SketchRaster {
  cv::Mat ink;               // CV_8UC1: 255 where there is ink, 0 elsewhere
  double mm_per_px = 1.0;    // edge length of one pixel on the paper
  Vec2 origin_mm{0.0, 0.0};  // paper position of the top-left corner of pixel (0, 0)

  // px is (column, row) in continuous pixel coordinates: pixel centres lie at +0.5.
  Vec2 px_to_mm(const Vec2& px) const { return origin_mm + px * mm_per_px; }
  Vec2 mm_to_px(const Vec2& mm) const { return (mm - origin_mm) / mm_per_px; }
  Vec2 pixel_centre_mm(int col, int row) const { return px_to_mm(Vec2(col + 0.5, row + 0.5)); }
};

}  // namespace aisketch
