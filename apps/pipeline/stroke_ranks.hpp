// The face parsing as a stroke rank map (planning/stroke_importance.hpp) for `--time-budget`: brows,
// eyes, nose, lips and mouth are features (never dropped); skin and glasses the face's contour; a band
// along the hair's and clothes' edges, ears, neck and accessories outlines; the inside of hair and
// clothes texture; the background (dropped first).
#pragma once

#include <opencv2/core.hpp>

namespace aisketch {

constexpr int kOutlineBandPx = 6;
constexpr int kFeatureBandPx = 6;

// `classes`: FaceClass per aligned pixel (vision/face_parsing.hpp), resized by nearest neighbour to
// `sketch_size` when the sketch has another size. `outline_band_px`: how far inside the hair and the
// clothes their outline reaches, in sketch pixels; `feature_band_px`: how far around the features their
// rank reaches, in sketch pixels. Empty in, empty out (the universal path).
cv::Mat stroke_ranks_from_parsing(const cv::Mat& classes, cv::Size sketch_size, int outline_band_px = kOutlineBandPx,
                                  int feature_band_px = kFeatureBandPx);

}  // namespace aisketch
