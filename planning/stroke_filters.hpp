// A detail knob applied after stroke extraction: strokes shorter than a length are dropped, and counted.
// (Specks of ink are dropped before it by core/ink_mask.hpp's remove_ink_specks, inside the extractor.)
#pragma once

#include <vector>

#include "core/stroke.hpp"

namespace aisketch {

// Removes strokes whose length (closed ones: their perimeter) is below min_mm; returns how many.
int drop_short_strokes(std::vector<Stroke>& strokes, double min_mm);

}  // namespace aisketch
