#include "vision/portrait_pipeline.hpp"

#include <chrono>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "core/named_enum.hpp"
#include "io/image_file.hpp"
#include "vision/face_outline.hpp"
#include "vision/photo_brows.hpp"
#include "vision/mouth_line.hpp"
#include "vision/photo_eyes.hpp"
#include "vision/photo_padding.hpp"
#include "vision/sketch_postprocess.hpp"

namespace aisketch {

namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

namespace {

cv::Mat check_photo(cv::Mat photo, const std::string& path, const PhotoLimits& limits) {
  const int lo = std::min(photo.cols, photo.rows), hi = std::max(photo.cols, photo.rows);
  if (lo < limits.min_side_px) {
    throw InputError("'" + path + "': the picture is " + std::to_string(photo.cols) + "x" + std::to_string(photo.rows) +
                     " px; a portrait needs at least " + std::to_string(limits.min_side_px) + " px on each side");
  }
  if (double(hi) / lo > limits.max_aspect) {
    std::ostringstream os;
    os.precision(3);
    os << "'" << path << "': the picture is " << photo.cols << "x" << photo.rows << " px, an aspect ratio of "
       << double(hi) / lo << ":1; portraits up to " << limits.max_aspect << ":1 are accepted";
    throw InputError(os.str());
  }
  return photo;
}

}  // namespace

cv::Mat read_photo(const std::string& path, const PhotoLimits& limits) {
  return check_photo(read_image_file(path, {limits.max_megapixels, true}), path, limits);
}

cv::Mat decode_photo(const std::string& bytes, const std::string& name, const PhotoLimits& limits) {
  return check_photo(decode_image_bytes(bytes, name, {limits.max_megapixels, true}), name, limits);
}

PortraitPipeline::PortraitPipeline(PortraitOptions options, std::unique_ptr<SketchSynthesizer> synthesizer,
                                   std::unique_ptr<FaceParser> parser)
    : options_(std::move(options)),
      landmarker_(options_.detector),
      synthesizer_(std::move(synthesizer)),
      parser_(std::move(parser)) {
  if (!synthesizer_) throw std::invalid_argument("PortraitPipeline needs a synthesizer");
  if (!parser_ && !options_.person_segmentation_model.empty() && !options_.parser.segmenter)
    options_.parser.segmenter = SelfieSegmenter::load(options_.person_segmentation_model);
  if (!parser_) parser_ = std::make_unique<LandmarkParser>(options_.parser);
  if (options_.alternatives < 1) throw InputError("--alternatives must be at least 1");
  if (!(options_.clutter_limit >= 0)) throw InputError("the background clutter limit must be 0 or more");
  if (options_.hair_style < 0 || (options_.hair_style > 0 && options_.hair_style > synthesizer_->style_count())) {
    throw InputError("--hair-style must be 1…" + std::to_string(synthesizer_->style_count()) + " (or 0 for none)");
  }
}

const std::vector<std::string>& background_mode_names() {
  static const std::vector<std::string> names = {"auto", "keep", "remove"};
  return names;
}

BackgroundMode parse_background_mode(const std::string& name) {
  return parse_named<BackgroundMode, InputError>(name, background_mode_names(), "--background");
}

const std::vector<std::string>& brow_source_names() {
  static const std::vector<std::string> names = {"global", "network", "photo"};
  return names;
}

BrowSource parse_brow_source(const std::string& name) {
  return parse_named<BrowSource, InputError>(name, brow_source_names(), "--brows-from");
}

std::string to_string(BrowSource source) { return brow_source_names()[std::size_t(source)]; }

const std::vector<std::string>& eye_source_names() {
  static const std::vector<std::string> names = {"network", "photo"};
  return names;
}

EyeSource parse_eye_source(const std::string& name) {
  return parse_named<EyeSource, InputError>(name, eye_source_names(), "--eyes-from");
}

std::string to_string(EyeSource source) { return eye_source_names()[std::size_t(source)]; }

const std::vector<std::string>& mouth_source_names() {
  static const std::vector<std::string> names = {"network", "line"};
  return names;
}

MouthSource parse_mouth_source(const std::string& name) {
  return parse_named<MouthSource, InputError>(name, mouth_source_names(), "--mouth-from");
}

std::string to_string(MouthSource source) { return mouth_source_names()[std::size_t(source)]; }

PortraitResult PortraitPipeline::run(const cv::Mat& photo) const { return synthesize(preprocess(photo)); }

PortraitResult PortraitPipeline::preprocess(const cv::Mat& original) const {
  PortraitResult r;
  Stopwatch clock;
  const cv::Mat photo = options_.fill_padding ? fill_photo_padding(original, {}, &r.padding_filled_px) : original;
  r.landmarks = landmarker_.detect(photo);
  r.timings.detect_ms = clock.lap();
  r.universal = !r.landmarks.has_value();
  if (r.universal) {
    const double s = double(options_.universal_width) / photo.cols;
    cv::resize(photo, r.aligned, {}, s, s, s < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
    r.to_aligned = cv::Matx23d(s, 0, 0, 0, s, 0);
    r.portrait = r.aligned;
    r.timings.align_ms = clock.lap();
  } else {
    AlignedFace a = align_face(photo, *r.landmarks, options_.alignment);
    r.aligned = a.image;
    r.outside_photo = a.outside;
    r.to_aligned = a.transform;
    r.aligned_landmarks = a.landmarks;
    r.timings.align_ms = clock.lap();
    r.classes = parser_->parse(r.aligned, *r.aligned_landmarks);
    r.timings.parse_ms = clock.lap();
    r.background_clutter = background_clutter(r.aligned, r.classes);
    r.background_removed =
        options_.background == BackgroundMode::remove ||
        (options_.background == BackgroundMode::automatic && r.background_clutter > options_.clutter_limit);
    r.portrait = r.background_removed ? remove_background(r.aligned, r.classes) : r.aligned;
    r.sparsity = sparsity_mask(r.classes, options_.sparsity);
    r.timings.masks_ms = clock.lap();
  }
  return r;
}

PortraitResult PortraitPipeline::synthesize(PortraitResult r) const {
  Stopwatch clock;
  std::vector<cv::Mat> raw;
  for (int i = 0; i < options_.alternatives; ++i)
    raw.push_back(synthesizer_->synthesize(r.portrait, i % synthesizer_->style_count()));
  cv::Mat hair;
  if (options_.hair_style > 0 && !r.universal) {
    const int style = (options_.hair_style - 1) % synthesizer_->style_count();
    hair = binary_picture(
        style < options_.alternatives ? raw[std::size_t(style)] : synthesizer_->synthesize(r.portrait, style),
        options_.threshold);
  }
  std::array<std::optional<LocalSketch>, 2> brows;
  if (!r.universal && options_.brows == BrowSource::network && brows_)
    brows = brows_->sketch_brows(r.aligned, *r.aligned_landmarks);
  if (!r.universal && options_.brows == BrowSource::photo)
    brows = photo_brows(r.aligned, r.classes, *r.aligned_landmarks);
  r.timings.synthesis_ms = clock.lap();
  for (int i = 0; i < options_.alternatives; ++i) {
    PortraitCandidate c;
    c.style = synthesizer_->style_name(i % synthesizer_->style_count());
    cv::Mat ink = ink_mask(raw[std::size_t(i)], options_.threshold);
    c.specks_removed = remove_ink_specks(ink, options_.min_speck_px);
    c.sketch = sketch_picture(ink);
    if (!r.universal) {
      c.sketch = replace_brows(c.sketch, r.classes, brows);
      c.brows_replaced = int(brows[0].has_value()) + int(brows[1].has_value());
      if (!hair.empty()) c.sketch = fuse_hair_style(c.sketch, hair, r.classes);
      if (options_.drop_background_ink) c.background_strokes_dropped = drop_background_ink(c.sketch, r.classes);
      if (options_.texture_dash_px > 0) {
        c.texture_dashes_dropped =
            drop_texture_dashes(c.sketch, class_mask(r.classes, {kHair, kCloth}), options_.texture_dash_px);
      }
      if (options_.skin_dash_px > 0) {
        c.skin_dashes_dropped =
            drop_texture_dashes(c.sketch, class_mask(r.classes, {kSkin, kNeck}), options_.skin_dash_px);
      }
      if (options_.drop_outside_ink) c.outside_ink_dropped_px = drop_ink_outside_photo(c.sketch, r.outside_photo);
      if (options_.hair != HairSource::network) {
        // Not where the crop lies beyond the photo: its repeated border streaks read as strands.
        cv::Mat hair_mask = class_mask(r.classes, {kHair});
        if (!r.outside_photo.empty()) hair_mask.setTo(0, r.outside_photo);
        c.hair_strands = draw_hair_strands(c.sketch, r.aligned, hair_mask, options_.hair, options_.hair_strands);
      }
      if (options_.open_filled_eyes)
        c.eyes_opened = open_filled_eyes(c.sketch, *r.aligned_landmarks, options_.eye_fill_limit);
      if (options_.renew_eyeballs) c.eyeballs_renewed = renew_eyeballs(c.sketch, *r.aligned_landmarks);
      if (options_.eyes == EyeSource::photo) {
        for (const PhotoEye& e : draw_photo_eyes(c.sketch, r.aligned, *r.aligned_landmarks, options_.photo_eyes))
          c.eyes_from_photo += e.drawn ? 1 : 0;
      }
      if (options_.mouth == MouthSource::line) c.mouth_line = draw_mouth_line(c.sketch, *r.aligned_landmarks);
      if (options_.close_face_outline)
        c.outline_gaps_closed = close_face_outline(c.sketch, r.aligned, r.classes, *r.aligned_landmarks).gaps;
    }
    r.candidates.push_back(std::move(c));
  }
  r.timings.post_ms = clock.lap();
  return r;
}

}  // namespace aisketch
