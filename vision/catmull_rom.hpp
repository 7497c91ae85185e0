// A Catmull–Rom curve through a few landmark points, sampled to whole pixels for cv::polylines: the
// smooth lids of the photo's eyes (photo_eyes.hpp) and the line between the lips (mouth_line.hpp).
// Units: the points' own (aligned-photo pixels).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace aisketch {

// The curve through `p` (its ends repeated as their own neighbours), `steps` samples per span, each
// rounded to the nearest pixel, and the last point itself; empty for an empty `p`.
std::vector<cv::Point> catmull_rom_through(const std::vector<cv::Point2d>& p, int steps);

}  // namespace aisketch
