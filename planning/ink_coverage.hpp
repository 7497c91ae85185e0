// How much of a straight pen-down step runs off a sketch's ink (grown by one pixel, the fidelity
// tolerance): for checking that a connection the planner adds redraws ink instead of adding its own.
#pragma once

#include "core/geometry.hpp"
#include "core/sketch_raster.hpp"

namespace aisketch {

// Length in sketch pixels of the step a → b (paper mm) off the grown ink, sampled every half pixel.
double off_ink_px(const SketchRaster& sketch, const Vec2& a_mm, const Vec2& b_mm);

}  // namespace aisketch
