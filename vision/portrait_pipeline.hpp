// Photo → candidate sketches: detection, alignment, parsing, background removal, M′, synthesis and
// post-processing. Without a face (or one under the minimum size) it takes the paper's universal path:
// the picture is synthesized as it is and only binarized.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/input_limits.hpp"
#include "vision/brow_sketcher.hpp"
#include "vision/face_alignment.hpp"
#include "vision/face_landmarks.hpp"
#include "vision/face_parsing.hpp"
#include "vision/hair_strands.hpp"
#include "vision/photo_eyes.hpp"
#include "vision/landmark_parser.hpp"
#include "vision/portrait_masks.hpp"
#include "vision/sketch_synthesizer.hpp"

namespace aisketch {

struct PhotoLimits {
  double max_megapixels = kInputLimits.max_megapixels;
  int min_side_px = 16;
  double max_aspect = 8.0;  // longer side / shorter side
};

// Upright BGR 8-bit; refuses (InputError) files that are not images and pictures that cannot be portraits.
cv::Mat read_photo(const std::string& path, const PhotoLimits& limits = {});
cv::Mat decode_photo(const std::string& bytes, const std::string& name, const PhotoLimits& limits = {});

// What synthesis sees around the person. Our landmark parser's person mask often cuts dark hair off a
// dark backdrop, and the white it leaves draws a false silhouette, so a plain background is kept as
// photographed; only a cluttered one (clutter above the limit) is removed. keep/remove force either.
enum class BackgroundMode { automatic, keep, remove };
BackgroundMode parse_background_mode(const std::string& name);  // "auto", "keep" or "remove"; InputError otherwise
const std::vector<std::string>& background_mode_names();        // in enum order

// Where the brows come from. global: as the global synthesizer drew them (often a thin outline);
// network: the local eyebrow network's, thinned to centre lines (needs set_brow_sketcher); photo:
// filled shapes taken from the photo, as the paper's sketches draw brows (photo_brows.hpp). A brow
// that network or photo does not find stays as the global synthesizer drew it.
enum class BrowSource { global, network, photo };
inline constexpr BrowSource kDefaultBrowSource = BrowSource::photo;
BrowSource parse_brow_source(const std::string& name);  // "global", "network" or "photo"; InputError otherwise
const std::vector<std::string>& brow_source_names();    // in enum order
std::string to_string(BrowSource source);

// Where the eyes come from. network: as synthesis drew them (an eye it filled with ink redrawn as
// lids and a pupil, a blank one given a pupil); photo: an almond with the iris filled in, found in the
// photo, as the paper's sketches draw eyes (photo_eyes.hpp). A closed or tiny eye stays as drawn.
enum class EyeSource { network, photo };
inline constexpr EyeSource kDefaultEyeSource = EyeSource::network;
EyeSource parse_eye_source(const std::string& name);  // "network" or "photo"; InputError otherwise
const std::vector<std::string>& eye_source_names();   // in enum order
std::string to_string(EyeSource source);

// The line where closed lips meet. network: as synthesis drew it (often a band's outline, two thin
// lines); line: one bold line along the lips' landmarks, as the paper draws it (mouth_line.hpp). An open
// mouth stays as drawn.
enum class MouthSource { network, line };
inline constexpr MouthSource kDefaultMouthSource = MouthSource::network;
MouthSource parse_mouth_source(const std::string& name);  // "network" or "line"; InputError otherwise
const std::vector<std::string>& mouth_source_names();     // in enum order
std::string to_string(MouthSource source);

struct PortraitOptions {
  FaceDetectorOptions detector;
  AlignmentSpec alignment;
  LandmarkParserOptions parser;
  SparsityMaskOptions sparsity;
  int alternatives = 1;  // candidate sketches, one per style in turn
  // Binarization of the synthesized sketch: ink where gray < threshold. 0.6 (was 0.5) keeps the
  // decoder's fainter lines; tuned on the validation split (docs/benchmarks.md).
  double threshold = 0.6;
  int min_speck_px = 40;  // ink components smaller than this are dropped after binarization
  BrowSource brows = kDefaultBrowSource;
  EyeSource eyes = kDefaultEyeSource;
  PhotoEyeOptions photo_eyes;  // with eyes photo
  MouthSource mouth = kDefaultMouthSource;
  HairSource hair = kDefaultHairSource;  // the hair's inner lines (hair_strands.hpp)
  HairStrandOptions hair_strands;        // with hair strands or traced
  bool renew_eyeballs = true;
  bool open_filled_eyes = true;  // an eye synthesis filled with ink is redrawn as lids and a pupil
  double eye_fill_limit =
      0.7;  // the share of an eye's polygon in ink past which it counts as filled (0: every open eye)
  bool drop_background_ink = true;  // ink beside the person, not on them (a kept backdrop's edges), is dropped
  // Dashes of hair and clothes texture no longer than this (aligned-face pixels, about 7 mm drawn)
  // are dropped (sketch_postprocess.hpp); 0 keeps them. Tuned on the tuning photos (docs/benchmarks.md).
  int texture_dash_px = 30;
  // Dots and dashes in the skin and neck (stubble, pores, a shadow's speckle) no longer than this
  // (aligned-face pixels) are dropped the same way; 0 keeps them. Off until chosen on the validation photos.
  int skin_dash_px = 0;
  bool drop_outside_ink = true;  // ink where the aligned crop lies beyond the photo is dropped
  // The jaw's outline drawn in where the sketch leaves it open, snapped to the photo's edges
  // (face_outline.hpp). Off until it is chosen on the validation photos.
  bool close_face_outline = false;
  bool fill_padding = true;  // fill flat padding at the photo's edge (photo_padding.hpp) before detection
  BackgroundMode background = BackgroundMode::automatic;
  double clutter_limit = 0.1;  // automatic removes a background with more Canny edges per pixel than this
  int hair_style = 0;          // style fusion: when > 0, every candidate's hair comes from this style (1-based)
  int universal_width = 512;   // the universal path scales the picture to this width
  // The person segmentation network (vision/segmentation/selfie_segmenter.hpp) the parser's silhouette
  // comes from; empty: GrabCut (parser.segmenter, when set, is used as it is).
  std::string person_segmentation_model;
};

struct PortraitCandidate {
  std::string style;
  cv::Mat sketch;  // CV_8UC1, 0 ink, 255 paper
  int eyeballs_renewed = 0;
  int eyes_opened = 0;                 // filled eyes redrawn as lids and a pupil
  int eyes_from_photo = 0;             // eyes drawn as an almond and a filled iris (options.eyes photo)
  bool mouth_line = false;             // the lips' meeting line redrawn as one line (options.mouth line)
  HairStrandStats hair_strands;        // strands traced along the photo's hair (options.hair)
  int background_strokes_dropped = 0;  // ink components beside the person
  int texture_dashes_dropped = 0;      // short dashes in the hair and clothes
  int skin_dashes_dropped = 0;         // short dashes and dots in the skin and neck (options.skin_dash_px)
  int outside_ink_dropped_px = 0;      // ink where the crop lies beyond the photo
  int outline_gaps_closed = 0;         // open runs of the jaw's outline drawn in
  int specks_removed = 0;
  int brows_replaced = 0;  // brows drawn by options.brows (not global): 0, 1 or 2
};

struct PortraitTimings {
  double detect_ms = 0, align_ms = 0, parse_ms = 0, masks_ms = 0, synthesis_ms = 0, post_ms = 0;
  double preprocess_ms() const { return detect_ms + align_ms + parse_ms + masks_ms; }
};

struct PortraitResult {
  bool universal = false;                  // no usable face
  std::optional<FaceLandmarks> landmarks;  // in the source photo
  std::optional<FaceLandmarks> aligned_landmarks;
  cv::Mat aligned;         // the photo synthesis saw before background removal
  cv::Mat outside_photo;   // 255 where `aligned` lies beyond the photo (face_alignment.hpp); empty when nowhere
  cv::Matx23d to_aligned;  // source photo pixel → aligned pixel
  cv::Mat classes;         // FaceClass per aligned pixel (empty on the universal path)
  cv::Mat sparsity;        // M′ (empty on the universal path)
  cv::Mat portrait;        // what synthesis sees: aligned, with the background white if removed
  bool background_removed = false;
  int padding_filled_px = 0;      // flat padding at the photo's edge, filled before anything else (photo_padding.hpp)
  double background_clutter = 0;  // see background_clutter(); 0 on the universal path
  std::vector<PortraitCandidate> candidates;
  PortraitTimings timings;
};

class PortraitPipeline {
 public:
  PortraitPipeline(PortraitOptions options, std::unique_ptr<SketchSynthesizer> synthesizer,
                   std::unique_ptr<FaceParser> parser = nullptr);
  PortraitResult run(const cv::Mat& photo_bgr) const;
  // The two halves of run: detection, alignment, parsing and masks; then synthesis and post-processing.
  PortraitResult preprocess(const cv::Mat& photo_bgr) const;
  PortraitResult synthesize(PortraitResult preprocessed) const;
  const SketchSynthesizer& synthesizer() const { return *synthesizer_; }
  const PortraitOptions& options() const { return options_; }
  // The local eyebrow network, used when options.brows is network; without one the brows stay as the
  // global synthesizer drew them.
  void set_brow_sketcher(std::unique_ptr<BrowSketcher> brows) { brows_ = std::move(brows); }

 private:
  PortraitOptions options_;
  FaceLandmarker landmarker_;
  std::unique_ptr<SketchSynthesizer> synthesizer_;
  std::unique_ptr<FaceParser> parser_;
  std::unique_ptr<BrowSketcher> brows_;
};

}  // namespace aisketch
