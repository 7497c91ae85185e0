#include "planning/raster_input.hpp"

#include <opencv2/imgproc.hpp>

#include "io/image_file.hpp"

namespace aisketch {

cv::Mat read_gray_image(const std::string& path, const RasterInputOptions& options) {
  return read_image_file(path, {options.max_megapixels, false});
}

SketchRaster fit_to_paper(const cv::Mat& ink, double paper_width_mm, double paper_height_mm) {
  SketchRaster r;
  r.ink = ink;
  r.mm_per_px = std::min(paper_width_mm / ink.cols, paper_height_mm / ink.rows);
  r.origin_mm = Vec2((paper_width_mm - ink.cols * r.mm_per_px) / 2.0, (paper_height_mm - ink.rows * r.mm_per_px) / 2.0);
  return r;
}

}  // namespace aisketch
