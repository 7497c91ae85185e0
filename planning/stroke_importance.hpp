// How much each stroke matters to the portrait, for dropping strokes to meet a drawing-time budget.
// What a stroke draws comes from a rank map beside the sketch (the caller derives it, e.g. from the face
// parsing classes): facial features are never dropped, then contours, outlines, texture; the background
// goes first.
// Without a map (a plain sketch, an SVG), length and position alone decide.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/sketch_raster.hpp"
#include "core/stroke.hpp"

namespace aisketch {

// Values of a rank map (CV_8UC1, the sketch's pixel grid); higher ranks are kept longer.
enum class StrokeRank : uint8_t {
  Unknown = 0,     // no information: length and position decide
  Background = 1,  // behind the person (a backdrop's edges, the photo's border): the first to go
  Texture = 2,     // inside hair, beards, clothes
  Outline = 3,     // hair and clothes outlines, ears, neck
  Contour = 4,     // the face's own outline and skin
  Feature = 5,     // brows, eyes, nose, lips, mouth and the lines just around them: always kept
};
constexpr int kStrokeRankCount = 6;

struct StrokeImportance {
  double score = 0.0;      // larger = kept longer; comparable within one sketch only
  bool essential = false;  // a facial feature: never dropped
  StrokeRank rank = StrokeRank::Unknown;
};

// `frame` places `ranks` on the paper (raster inputs); without it, or with an empty map, every stroke is
// Unknown. The score is the stroke's length in mm times its rank's weight times its centrality (1 at
// the centre of the drawing's strokes, ½ at the farthest stroke point).
std::vector<StrokeImportance> stroke_importance(const std::vector<Stroke>& strokes,
                                                const std::optional<SketchRaster>& frame = std::nullopt,
                                                const cv::Mat& ranks = {});

// The rank most of a stroke's points lie on (ties: the higher); Unknown off the map.
StrokeRank stroke_rank(const Stroke& stroke, const SketchRaster& frame, const cv::Mat& ranks);

}  // namespace aisketch
