// Detail knobs applied around stroke extraction: specks of ink below an area are dropped before it,
// strokes shorter than a length after it. Both report how much they removed.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/stroke.hpp"

namespace aisketch {

// Removes 8-connected ink components (non-zero pixels) smaller than min_area_px; returns how many.
int remove_specks(cv::Mat& ink, int min_area_px);

// Removes strokes whose length (closed ones: their perimeter) is below min_mm; returns how many.
int drop_short_strokes(std::vector<Stroke>& strokes, double min_mm);

}  // namespace aisketch
