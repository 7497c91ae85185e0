// Synthesis benchmark against the AiSketcher paper's own sketches of the same photos
// (../shared/corpus/aisketcher with_preprocessing and without_preprocessing), for the classical xdog
// synthesizer, the AdaIN ablations found under --ablations, decoders named with --model, and the full
// model (committed decoder, brows from the photo, post-processing). Per photo, against the paper's sketch:
// line agreement (centre-line F at 3 px after an affine registration), pen-down (centre-line) length,
// stroke count and drawing time on the arm (the firmware model, ATmega2560 CPU) of both under the same
// planner, the share of pen-down length in strokes under 3 mm, and the ink outside the person's
// silhouette grown by 10 px (and the part of it the paper does not draw). Medians on the held-out
// quarter (data/splits/aisketcher.json: no training saw those photos or sketches) and on all photos,
// or on the validation photos of --validation-split alone (for tuning). For the last variant, also
// part by part (vision/sketch_parts.hpp: hair, face outline, brows, eyes, nose, mouth, ears, neck and
// clothes by our parsing, and fixed bands of the frame), the paper's lines on our background, and the
// hair's fragmentation, against issue 38's targets. Renders a picture grid of held-out photos (photo |
// paper | ours | our planned drawing) and a per-part grid; with --looks, keeps count of how often the
// held-out quarter has been measured.
#include <array>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/corpus/held_out_split.hpp"
#include "apps/pipeline/model_paths.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "benchmarks/report_format.hpp"
#include "core/ink_mask.hpp"
#include "core/ink_thinning.hpp"
#include "core/number_text.hpp"
#include "io/image_file.hpp"
#include "kinematics/workcell.hpp"
#include "planning/stroke_renderer.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"
#include "vision/memory_reuse.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/sketch_agreement.hpp"
#include "vision/sketch_parts.hpp"
#include "vision/sketch_postprocess.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"
#include "vision/synthesis/brow_synthesizer.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

constexpr double kShortStrokeMm = 3.0;  // strokes shorter than this are "dashes"
constexpr int kSilhouetteGrowPx = 10;   // the person's silhouette grown by this before counting ink outside it

// One sketch through the planner: what a person and the arm see of it.
struct SketchMeasure {
  double strokes = 0, pen_down_mm = 0, short_share = 0, on_arm_s = 0;
  cv::Mat preview;
};

struct PhotoRow {
  bool held_out = false, plain_background = false;
  SketchMeasure paper;
  double paper_outside_share = 0;  // the paper's sketch, registered into our frame, against our silhouette
  // The last variant (the full model) against the paper's sketch, part by part (vision/sketch_parts.hpp);
  // the overlay and each part's box in it kept for held-out photos (the per-part grid).
  std::optional<SketchPartsAgreement> parts;
  std::array<cv::Rect, kSketchPartCount> part_boxes{};
  cv::Mat photo_cell;
};

// Per variant, one entry per photo (in photo order).
struct VariantRow {
  double f = 0, ink_ratio = 0, synth_ms = 0, outside_share = 0;
  double stray_outside_share =
      0;  // of the ink outside the silhouette, that farther than 3 px from the paper's lines, as a share of all ink
  SketchMeasure ours;
};

struct Variant {
  std::string name, description;
  std::unique_ptr<PortraitPipeline> pipeline;
  std::vector<VariantRow> rows;
  bool own_preprocess =
      false;  // its front-end differs from the first variant's (padding fill off, or the alignment's blur)
};

struct Photo {
  fs::path photo, paper;
  bool aligned_set;
};

// The share of a picture's pixels in mid-tones (gray 60–225): a photo has many, a line drawing almost
// none (the paper's sketches: under 1 %).
double mid_tone_share(const fs::path& file) {
  const cv::Mat g = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (g.empty()) return 0;
  return double(cv::countNonZero((g >= 60) & (g <= 225))) / double(g.total());
}

// Every NAME.jpg beside a NAME_final.jpg in the two folders, in natural order. A pair whose files are
// the wrong way round (the corpus ships with_preprocessing/d30.jpg as the sketch and d30_final.jpg as
// the photo) is taken the right way round, with a note on stderr.
std::vector<Photo> corpus(const fs::path& shared) {
  std::vector<Photo> out;
  for (const auto& [dir, aligned] :
       {std::pair{"with_preprocessing", true}, std::pair{"without_preprocessing", false}}) {
    const fs::path base = shared / "corpus/aisketcher" / dir;
    if (!fs::is_directory(base)) continue;
    std::vector<Photo> set;
    for (const auto& e : fs::directory_iterator(base)) {
      const std::string stem = e.path().stem().string();
      const fs::path sketch = base / (stem + "_final.jpg");
      if (e.path().extension() == ".jpg" && stem.find("_final") == std::string::npos && fs::exists(sketch)) {
        if (mid_tone_share(e.path()) < 0.05 && mid_tone_share(sketch) > 0.2) {
          std::cerr << "note: " << dir << "/" << stem << ": " << sketch.filename().string() << " is the photo and "
                    << e.path().filename().string() << " the sketch; taken that way round\n";
          set.push_back({sketch, e.path(), aligned});
        } else {
          set.push_back({e.path(), sketch, aligned});
        }
      }
    }
    std::sort(set.begin(), set.end(), [](const Photo& x, const Photo& y) {
      // By the pair's name (a swapped pair's photo is NAME_final).
      const auto name = [](const Photo& p) {
        const std::string stem = p.photo.stem().string();
        return stem.substr(0, stem.find("_final"));
      };
      const std::string a = name(x), b = name(y);
      return a.size() != b.size() ? a.size() < b.size() : a < b;
    });
    out.insert(out.end(), set.begin(), set.end());
  }
  return out;
}

cv::Mat cell(const cv::Mat& img, int h) {
  cv::Mat bgr = img.channels() == 1 ? cv::Mat() : img;
  if (img.channels() == 1) cv::cvtColor(img, bgr, cv::COLOR_GRAY2BGR);
  const int w = h * 3 / 4;
  const double s = std::min(double(w) / bgr.cols, double(h) / bgr.rows);
  cv::Mat scaled, out(h, w, CV_8UC3, cv::Scalar::all(255));
  cv::resize(bgr, scaled, {}, s, s, cv::INTER_AREA);
  scaled.copyTo(out(cv::Rect((w - scaled.cols) / 2, (h - scaled.rows) / 2, scaled.cols, scaled.rows)));
  return out;
}

// A line of small text at the cell's foot (in place).
cv::Mat labelled(cv::Mat img, const std::string& text) {
  cv::putText(img, text, {6, img.rows - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 200), 1, cv::LINE_AA);
  return img;
}

SketchMeasure measure_sketch(const cv::Mat& sketch, PlanOptions options, const std::string& name, bool preview) {
  options.input = name;
  options.raster = sketch;
  const PlanOutcome o = run_plan_pipeline(options);
  SketchMeasure m;
  m.strokes = double(o.plan.strokes.size());
  double short_mm = 0;
  for (const Stroke& s : o.plan.strokes) {
    const double len = s.length();
    m.pen_down_mm += len;
    if (len < kShortStrokeMm) short_mm += len;
  }
  m.short_share = m.pen_down_mm > 0 ? short_mm / m.pen_down_mm : 0;
  m.on_arm_s = o.trajectory.samples.empty()
                   ? 0.0
                   : seconds_on_board(trajectory_to_gcode(o.trajectory, options.profile), options.profile)
                         .value_or(o.trajectory.duration());
  if (preview) {
    const Workcell wc(options.profile);
    m.preview =
        render_plan_preview(o.plan, wc.paper_width_mm(), wc.paper_height_mm(), options.profile.pen_width_mm, 3.0);
  }
  return m;
}

// Ink outside the person (every parsed class but the background) grown by kSilhouetteGrowPx, as a
// share of all ink; 0 without a parsing.
double ink_outside_silhouette(const cv::Mat& sketch, const cv::Mat& classes) {
  if (classes.empty()) return 0;
  const cv::Mat grown = grown_person_mask(classes, sketch.size(), kSilhouetteGrowPx);
  const cv::Mat ink = sketch < 128;
  const int all = cv::countNonZero(ink);
  return all > 0 ? cv::countNonZero(ink & ~grown) / double(all) : 0.0;
}

// The part of ink_outside_silhouette that the paper's sketch (in our frame) has no ink within
// kStrayTolerancePx of: the backdrop's edges and dashes, not the hair and shoulders our parsing
// misses and the paper draws.
double stray_ink_outside_silhouette(const cv::Mat& sketch, const cv::Mat& classes, const cv::Mat& paper_in_ours) {
  constexpr double kStrayTolerancePx = 3.0;
  if (classes.empty()) return 0;
  const cv::Mat grown = grown_person_mask(classes, sketch.size(), kSilhouetteGrowPx);
  const cv::Mat ink = sketch < 128;
  const int all = cv::countNonZero(ink);
  if (all == 0) return 0;
  cv::Mat to_paper;
  cv::distanceTransform(paper_in_ours >= 128, to_paper, cv::DIST_L2, 3);
  return cv::countNonZero(ink & ~grown & (to_paper > kStrayTolerancePx)) / double(all);
}

// Where the paper's centre lines go without one of ours within kLineTolerancePx, and ours without
// one of the paper's, both in our frame: each side's line pixels and those unmatched, by the region our parsing put them in (the person's outline is
// the band of kOutlineBandPx either side of the silhouette's edge, before the class is looked at).
nlohmann::json missed_by_region(const cv::Mat& ours, const cv::Mat& paper_in_ours, const cv::Mat& parsed) {
  constexpr double kLineTolerancePx = 3.0;
  cv::Mat classes = parsed;
  if (classes.size() != ours.size()) cv::resize(parsed, classes, ours.size(), 0, 0, cv::INTER_NEAREST);
  constexpr int kOutlineBandPx = 6;
  const cv::Mat theirs = thin_ink(paper_in_ours < 128), mine = thin_ink(ours < 128);
  cv::Mat dist;
  cv::distanceTransform(mine == 0, dist, cv::DIST_L2, 3);
  const cv::Mat person = grown_person_mask(classes, ours.size(), 0);
  cv::Mat edge_dist_in, edge_dist_out;
  cv::distanceTransform(person, edge_dist_in, cv::DIST_L2, 3);
  cv::distanceTransform(~person, edge_dist_out, cv::DIST_L2, 3);
  auto region = [&](int y, int x) -> const char* {
    const float to_edge = person.at<uint8_t>(y, x) ? edge_dist_in.at<float>(y, x) : edge_dist_out.at<float>(y, x);
    if (to_edge <= kOutlineBandPx) return "outline";
    switch (classes.at<uint8_t>(y, x)) {
      case kBackground: return "background";
      case kHair:
      case kHat: return "hair";
      case kNeck:
      case kCloth:
      case kNecklace: return "neck_cloth";
      case kFirstEye:
      case kSecondEye:
      case kGlasses: return "eyes";
      case kFirstBrow:
      case kSecondBrow: return "brows";
      case kNose: return "nose";
      case kMouth:
      case kUpperLip:
      case kLowerLip: return "mouth";
      default: return "face";
    }
  };
  cv::Mat dist_theirs;
  cv::distanceTransform(theirs == 0, dist_theirs, cv::DIST_L2, 3);
  std::map<std::string, std::array<int, 4>>
      counts;  // region → paper's line pixels, those missed, our line pixels, those stray
  for (int y = 0; y < theirs.rows; ++y)
    for (int x = 0; x < theirs.cols; ++x) {
      if (theirs.at<uint8_t>(y, x)) {
        auto& c = counts[region(y, x)];
        ++c[0];
        if (dist.at<float>(y, x) > kLineTolerancePx) ++c[1];
      }
      if (mine.at<uint8_t>(y, x)) {
        auto& c = counts[region(y, x)];
        ++c[2];
        if (dist_theirs.at<float>(y, x) > kLineTolerancePx) ++c[3];
      }
    }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, c] : counts)
    out[name] = {{"paper_px", c[0]}, {"missed_px", c[1]}, {"ours_px", c[2]}, {"stray_px", c[3]}};
  return out;
}

// At most `limit` photos of each set (0: all), in corpus order; only the held-out ones, or only the
// tuning ones (the rest), or only the tuning ones that `validation` holds out, if asked.
std::vector<Photo> take_photos(const std::vector<Photo>& all, int limit, const HeldOutSplit& split, bool held_out_only,
                               bool tuning_only, const HeldOutSplit& validation) {
  std::vector<Photo> photos;
  std::map<bool, int> taken;
  for (const Photo& p : all) {
    const bool held = split.held_out(p.photo);
    if ((held_out_only && !held) || (tuning_only && held)) continue;
    if (validation.size() > 0 && (held || !validation.held_out(p.photo))) continue;
    if (limit == 0 || taken[p.aligned_set]++ < limit) photos.push_back(p);
  }
  return photos;
}

// The full model's post-processing as --full-option KEY=VALUE sets it, for tuning sweeps on the
// tuning or validation photos; throws, naming the key or value, on anything else.
PortraitOptions full_options(const std::vector<std::string>& settings) {
  PortraitOptions po;
  // As `draw` runs: the silhouette from the learned segmentation (segmentation=grabcut for the old one).
  const std::string segmentation_model =
      std::string(AISKETCH_BENCH_DATA_DIR) + "/models/mediapipe-selfie-segmentation/selfie_segmentation.tflite";
  po.person_segmentation_model = segmentation_model;
  for (const std::string& kv : settings) {
    const auto eq = kv.find('=');
    const std::string key = kv.substr(0, eq), value = eq == std::string::npos ? "" : kv.substr(eq + 1);
    if (key == "segmentation") {
      po.person_segmentation_model =
          parse_person_segmentation(value) == PersonSegmentation::Learned ? segmentation_model : std::string();
      continue;
    }
    if (key == "eyes") {
      po.eyes = parse_eye_source(value);
      continue;
    }
    if (key == "hair") {
      po.hair = parse_hair_source(value);
      continue;
    }
    if (key == "mouth") {
      po.mouth = parse_mouth_source(value);
      continue;
    }
    if (key == "brows") {
      const auto& names = brow_source_names();
      const auto it = std::find(names.begin(), names.end(), value);
      if (it == names.end())
        throw std::invalid_argument("--full-option '" + kv + "': brows must be photo, global or network");
      po.brows = BrowSource(it - names.begin());
      continue;
    }
    const std::optional<double> parsed = parse_number(value);
    if (!parsed) throw std::invalid_argument("--full-option '" + kv + "': the value must be a number");
    const double v = *parsed;
    const bool on_off = v == 0 || v == 1;
    if (key == "threshold" && v > 0 && v < 1)
      po.threshold = v;
    else if (key == "min-speck" && v >= 0)
      po.min_speck_px = int(v);
    else if (key == "texture-dashes" && v >= 0)
      po.texture_dash_px = int(v);
    else if (key == "skin-dashes" && v >= 0)
      po.skin_dash_px = int(v);
    else if (key == "padding-fill" && on_off)
      po.fill_padding = v == 1;
    else if (key == "eye-redraw" && on_off)
      po.open_filled_eyes = v == 1;
    else if (key == "drop-background-ink" && on_off)
      po.drop_background_ink = v == 1;
    else if (key == "eye-fill-limit" && v >= 0 && v <= 1)
      po.eye_fill_limit = v;
    else if (key == "eye-grow-width" && v >= 0.5 && v <= 2)
      po.photo_eyes.grow_width = v;
    else if (key == "eye-grow-height" && v >= 0.5 && v <= 2)
      po.photo_eyes.grow_height = v;
    else if (key == "iris-radius" && v > 0 && v < 0.5)
      po.photo_eyes.iris_radius = v;
    else if (key == "eye-clear-rim" && v >= 0 && v < 0.5)
      po.photo_eyes.clear_rim = v;
    else if (key == "strand-min-sep" && v >= 1 && v <= 100)
      po.hair_strands.min_separation_px = v;
    else if (key == "strand-max-sep" && v >= 1 && v <= 200)
      po.hair_strands.max_separation_px = v;
    else if (key == "strand-min-length" && v >= 1 && v <= 600)
      po.hair_strands.min_length_px = v;
    else if (key == "strand-coherence" && v >= 0 && v < 1)
      po.hair_strands.min_coherence = v;
    else if (key == "strand-sigma" && v > 0 && v <= 20)
      po.hair_strands.tensor_sigma_px = v;
    else if (key == "strand-turn" && v > 0 && v <= 90)
      po.hair_strands.max_turn_deg = v;
    else if (key == "close-outline" && on_off)
      po.close_face_outline = v == 1;
    else
      throw std::invalid_argument(
          "--full-option '" + kv +
          "': the key must be threshold or eye-fill-limit (0..1), eye-grow-width or eye-grow-height (0.5..2), "
          "iris-radius or eye-clear-rim (eye widths, under 0.5), min-speck, texture-dashes or skin-dashes (px, >= 0), "
          "strand-min-sep (1..100 px), strand-max-sep (1..200 px), strand-min-length (1..600 px), strand-coherence "
          "(0..1), strand-sigma (px, up to 20), strand-turn (degrees, up to 90), hair (network, strands or traced), "
          "padding-fill, eye-redraw, "
          "drop-background-ink or close-outline (0 or 1), brows (photo, global or network), eyes (network or photo), "
          "mouth (network "
          "or line) or segmentation (learned or grabcut)");
  }
  return po;
}

// xdog, then the AdaIN ablations found under `ablations`, the decoders of --model (with the full
// model's post-processing), then the full model (the committed decoder unless `full_decoder` names
// one); AdaIN variants use the paper's training-split sketches as their style.
std::vector<Variant> load_variants(const std::string& ablations, const std::vector<std::string>& models,
                                   const std::vector<std::string>& style_sketches, int threads, bool xdog,
                                   bool post_ablation, const PortraitOptions& full_post,
                                   const std::string& full_decoder) {
  const SynthesisWeights w = find_synthesis_weights({}, full_decoder);
  std::vector<Variant> variants;
  auto adain = [&](const std::string& name, const std::string& description, const std::string& model, bool full,
                   PortraitOptions po = {}) {
    AdainSynthesizerOptions o;
    o.encoder_path = w.encoder, o.model_path = model, o.model_styles = false, o.threads = threads;
    auto s = AdainSynthesizer::load(o);
    s->add_style("paper",
                 style_sketches);  // the paper's default style: the moments of its own (training-split) sketches
    po.person_segmentation_model = full_post.person_segmentation_model;  // every variant's front-end, as draw's
    po.renew_eyeballs = po.renew_eyeballs && full;
    po.open_filled_eyes = po.open_filled_eyes && full;
    po.drop_background_ink = po.drop_background_ink && full;
    po.drop_outside_ink = po.drop_outside_ink && full;
    if (!full) po.texture_dash_px = 0;
    const bool own_front = !po.fill_padding || po.alignment.outside_blur_px != AlignmentSpec{}.outside_blur_px;
    Variant v{name, description, std::make_unique<PortraitPipeline>(po, std::move(s)), {}, own_front};
    if (full && !w.brows.empty()) v.pipeline->set_brow_sketcher(BrowSynthesizer::load(w.brows));
    variants.push_back(std::move(v));
  };
  PortraitOptions xdog_options;
  xdog_options.person_segmentation_model = full_post.person_segmentation_model;
  if (xdog || !w.adain_ready())
    variants.push_back({"xdog",
                        "classical flow-guided DoG, post-processed",
                        std::make_unique<PortraitPipeline>(xdog_options, std::make_unique<XdogSynthesizer>()),
                        {}});
  if (!w.adain_ready()) {
    std::cerr << "warning: " << w.missing << "; only xdog is measured" << std::endl;
    return variants;
  }
  const std::pair<const char*, const char*> runs[] = {
      {"base", "AdaIN base (content + style)"},
      {"consistency", "+ self-consistency"},
      {"global", "+ global sparsity"},
      {"compositional", "+ compositional sparsity"},
      {"unpaired", "the decoder before paired supervision (12,045 steps), brows from the photo, post-processing"},
      {"paired-10",
       "the first paired fine-tune (paired weight 10, 1,305 steps), brows from the photo, post-processing"}};
  for (const auto& [dir, description] : runs) {
    // A committed decoder (DIR/base.safetensors) or a training run's export (DIR/base/model.safetensors).
    fs::path m = fs::path(ablations) / (std::string(dir) + ".safetensors");
    if (!fs::exists(m)) m = fs::path(ablations) / dir / "model.safetensors";
    if (!ablations.empty() && fs::exists(m))
      adain(dir, description, m.string(), std::string(dir) == "unpaired" || std::string(dir) == "paired-10");
    else if (!ablations.empty())
      std::cerr << "warning: no '" << dir << "' ablation under '" << ablations << "'" << std::endl;
  }
  for (const std::string& spec : models) {
    const auto eq = spec.find('=');
    const std::string name = eq == std::string::npos ? fs::path(spec).stem().string() : spec.substr(0, eq);
    const std::string path = eq == std::string::npos ? spec : spec.substr(eq + 1);
    adain(name, "decoder " + fs::path(path).filename().string() + ", brows from the photo, post-processing", path, true,
          full_post);
  }
  if (post_ablation) {
    PortraitOptions no_padding, no_eyes, no_background, no_outside, network_brows, global_brows, no_dashes;
    no_dashes.texture_dash_px = 0;
    network_brows.brows = BrowSource::network;
    global_brows.brows = BrowSource::global;
    no_padding.fill_padding = false;
    no_outside.drop_outside_ink = false;
    no_outside.alignment.outside_blur_px = 0;
    no_eyes.open_filled_eyes = false;
    no_background.drop_background_ink = false;
    adain("full-keeping-background-ink", "full model without dropping ink beside the person", w.model, true,
          no_background);
    adain("full-no-padding-fill", "full model without filling the photo's padding", w.model, true, no_padding);
    adain("full-keeping-beyond-photo", "full model without blurring, or dropping the ink of, the crop beyond the photo",
          w.model, true, no_outside);
    adain("full-keeping-texture-dashes", "full model without dropping the short dashes of hair and clothes texture",
          w.model, true, no_dashes);
    adain("full-no-eye-redraw", "full model without redrawing filled eyes", w.model, true, no_eyes);
    adain("full-network-brows", "full model with the local eyebrow network's brows (thinned) instead of the photo's",
          w.model, true, network_brows);
    adain("full-global-brows", "full model with the brows as the decoder drew them", w.model, true, global_brows);
  }
  adain("full",
        std::string("full model: ")
            .append(full_decoder.empty() ? "committed decoder (paired supervision)"
                                         : "decoder " + fs::path(full_decoder).filename().string())
            .append(", brows from the photo, post-processing"),
        w.model, true, full_post);
  return variants;
}

// Two starting guesses for registering a sketch of `pre` onto the paper's: the same framing as ours
// (scaled), or the photo's framing.
std::vector<cv::Matx23d> registration_guesses(const PortraitResult& pre, const cv::Mat& photo, const cv::Mat& paper) {
  const cv::Matx33d to_aligned(pre.to_aligned(0, 0), pre.to_aligned(0, 1), pre.to_aligned(0, 2), pre.to_aligned(1, 0),
                               pre.to_aligned(1, 1), pre.to_aligned(1, 2), 0, 0, 1);
  const double s_photo = double(paper.cols) / photo.cols, s_same = double(paper.cols) / pre.aligned.cols;
  const cv::Matx33d via_photo = cv::Matx33d(s_photo, 0, 0, 0, s_photo, 0, 0, 0, 1) * to_aligned.inv();
  return {cv::Matx23d(s_same, 0, 0, 0, s_same, 0), cv::Matx23d(via_photo(0, 0), via_photo(0, 1), via_photo(0, 2),
                                                               via_photo(1, 0), via_photo(1, 1), via_photo(1, 2))};
}

// Millimetres on the paper per sketch pixel: the planner places the sketch at the largest uniform
// scale that fits the paper (planning/raster_input.hpp).
double mm_per_sketch_px(const RobotProfile& profile, cv::Size sketch) {
  const Workcell wc(profile);
  return std::min(wc.paper_width_mm() / sketch.width, wc.paper_height_mm() / sketch.height);
}

nlohmann::json counts_json(const LineCounts& c) {
  return {{"f", c.f()},
          {"recall", c.recall()},
          {"precision", c.precision()},
          {"paper_px", c.reference_px},
          {"ours_px", c.ours_px}};
}

nlohmann::json parts_json(const SketchPartsAgreement& a) {
  nlohmann::json parts = nlohmann::json::object(), bands = nlohmann::json::object();
  for (int k = 0; k < kSketchPartCount; ++k)
    parts[sketch_part_name(SketchPart(k))] = counts_json(a.parts[std::size_t(k)]);
  for (int k = 0; k < kFrameBandCount; ++k) bands[frame_band_name(FrameBand(k))] = counts_json(a.bands[std::size_t(k)]);
  return {{"parts", parts},
          {"bands", bands},
          {"whole_in_our_frame", counts_json(a.whole)},
          {"paper_ink_on_our_background", a.reference_on_background_share},
          {"hair_short_piece_share", {{"ours", a.ours_hair_short_share}, {"paper", a.reference_hair_short_share}}},
          {"hair_half_length_piece_mm",
           {{"ours", a.ours_hair_half_length_mm}, {"paper", a.reference_hair_half_length_mm}}}};
}

nlohmann::json measure_json(const SketchMeasure& m) {
  return {
      {"strokes", m.strokes}, {"pen_down_mm", m.pen_down_mm}, {"short_share", m.short_share}, {"on_arm_s", m.on_arm_s}};
}

// One photo through every variant: appends a row to each variant and returns the photo's JSON and
// its grid cells (photo | paper | the grid variant's sketch | its planned drawing).
nlohmann::json measure_photo(const Photo& ph, bool held_out, std::vector<Variant>& variants,
                             const std::string& grid_variant, const PlanOptions& plan_options, PhotoRow& prow,
                             std::vector<cv::Mat>& cells, bool part_picture) {
  const cv::Mat photo = read_photo(ph.photo.string());
  const cv::Mat paper = binary_picture(read_image_file(ph.paper.string(), {kInputLimits.max_megapixels, false}), 0.5);
  // The front-end most variants share (the first's when every variant has its own, as a --full-option
  // changing the front-end makes the full model's).
  auto shared_front =
      std::find_if(variants.begin(), variants.end(), [](const Variant& v) { return !v.own_preprocess; });
  if (shared_front == variants.end()) shared_front = variants.begin();
  const PortraitResult pre = shared_front->pipeline->preprocess(photo);
  prow.held_out = held_out;
  prow.plain_background = !pre.background_removed && !pre.universal;
  prow.paper = measure_sketch(paper, plan_options, ph.paper.string(), false);
  nlohmann::json row = {{"photo", ph.photo.filename().string()},
                        {"set", ph.aligned_set ? "with_preprocessing" : "without_preprocessing"},
                        {"held_out", held_out},
                        {"universal", pre.universal},
                        {"plain_background", prow.plain_background},
                        {"paper", measure_json(prow.paper)}};
  const std::vector<cv::Matx23d> guesses = registration_guesses(pre, photo, paper);
  cells = {cell(photo, 240), cell(paper, 240)};
  for (Variant& v : variants) {
    const bool in_grid = held_out && v.name == grid_variant;
    const PortraitResult r = v.own_preprocess ? v.pipeline->run(photo) : v.pipeline->synthesize(pre);
    const cv::Mat& sketch = r.candidates[0].sketch;
    const SketchAgreement a =
        compare_sketches(sketch, paper, v.own_preprocess ? registration_guesses(r, photo, paper) : guesses);
    VariantRow vr;
    vr.f = a.f;
    vr.ink_ratio = a.ink_reference > 0 ? a.ink_ours / a.ink_reference : 0;
    vr.synth_ms = r.timings.synthesis_ms;
    vr.outside_share = ink_outside_silhouette(sketch, r.classes);
    cv::Mat paper_in_ours;  // the paper's sketch in this variant's frame (the inverse of its registration)
    {
      cv::Mat back;
      cv::invertAffineTransform(cv::Mat(a.ours_to_reference), back);
      cv::warpAffine(paper, paper_in_ours, back, sketch.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT,
                     cv::Scalar(255));
    }
    vr.stray_outside_share = stray_ink_outside_silhouette(sketch, r.classes, paper_in_ours);
    vr.ours = measure_sketch(sketch, plan_options, ph.photo.string(), in_grid);
    row[v.name] = measure_json(vr.ours);
    row[v.name].update({{"f", a.f},
                        {"precision", a.precision},
                        {"recall", a.recall},
                        {"ecc", a.correlation},
                        {"ink", a.ink_ours},
                        {"ink_paper", a.ink_reference},
                        {"ink_outside_silhouette", vr.outside_share},
                        {"stray_ink_outside_silhouette", vr.stray_outside_share},
                        {"synthesis_ms", vr.synth_ms}});
    if (in_grid) {
      cells.push_back(cell(sketch, 240));
      cells.push_back(labelled(cell(vr.ours.preview, 240), fmt(vr.ours.on_arm_s) + " s on the arm"));
      labelled(cells[1], fmt(prow.paper.on_arm_s) + " s on the arm");
    }
    if (&v == &variants.back() && !pre.classes.empty()) {
      // The paper's sketch in our frame, against the same silhouette.
      const cv::Mat& in_ours = paper_in_ours;
      prow.paper_outside_share = ink_outside_silhouette(in_ours, pre.classes);
      row["paper"]["ink_outside_silhouette"] = prow.paper_outside_share;
      row[v.name]["missed_by_region"] = missed_by_region(sketch, in_ours, pre.classes);
      const cv::Mat& classes = r.classes.empty() ? pre.classes : r.classes;
      prow.parts = compare_by_part(sketch, in_ours, classes, mm_per_sketch_px(plan_options.profile, sketch.size()), 3.0,
                                   part_picture);
      row[v.name]["by_part"] = parts_json(*prow.parts);
      if (part_picture) {
        const cv::Mat regions = part_regions(classes, sketch.size());
        for (int k = 0; k < kSketchPartCount; ++k) {
          cv::Mat pts;
          cv::findNonZero(regions == k, pts);
          if (!pts.empty()) prow.part_boxes[std::size_t(k)] = cv::boundingRect(pts);
        }
        prow.photo_cell = cells.front();
      }
    }
    v.rows.push_back(std::move(vr));
  }
  return row;
}

double ratio(double ours, double paper) { return paper > 0 ? ours / paper : 0.0; }

// The medians of one variant over the photos `take` accepts.
struct Medians {
  double f = 0, ink = 0, length = 0, strokes = 0, time = 0, short_share = 0, outside_plain = 0, stray_outside_plain = 0,
         synth_ms = 0, on_arm_s = 0;
  int photos = 0, plain = 0;
};

Medians medians_of(const Variant& v, const std::vector<PhotoRow>& prows,
                   const std::function<bool(const PhotoRow&)>& take) {
  std::vector<double> f, ink, len, st, t, sh, out, stray, ms, arm;
  Medians m;
  for (std::size_t i = 0; i < prows.size(); ++i) {
    if (!take(prows[i])) continue;
    const VariantRow& r = v.rows[i];
    const SketchMeasure& p = prows[i].paper;
    f.push_back(r.f), ink.push_back(r.ink_ratio), ms.push_back(r.synth_ms), arm.push_back(r.ours.on_arm_s);
    len.push_back(ratio(r.ours.pen_down_mm, p.pen_down_mm)), st.push_back(ratio(r.ours.strokes, p.strokes)),
        t.push_back(ratio(r.ours.on_arm_s, p.on_arm_s));
    sh.push_back(r.ours.short_share);
    if (prows[i].plain_background) out.push_back(r.outside_share), stray.push_back(r.stray_outside_share);
    ++m.photos;
  }
  m.plain = int(out.size());
  m.f = median(f), m.ink = median(ink), m.length = median(len), m.strokes = median(st), m.time = median(t),
  m.short_share = median(sh);
  m.outside_plain = median(out), m.stray_outside_plain = median(stray), m.synth_ms = median(ms),
  m.on_arm_s = median(arm);
  return m;
}

nlohmann::json medians_json(const Medians& m) {
  return {{"photos", m.photos},
          {"median_f", m.f},
          {"median_ink_ratio", m.ink},
          {"median_length_ratio", m.length},
          {"median_stroke_ratio", m.strokes},
          {"median_time_ratio", m.time},
          {"median_on_arm_s", m.on_arm_s},
          {"median_short_stroke_share", m.short_share},
          {"plain_background_photos", m.plain},
          {"median_ink_outside_silhouette_plain", m.outside_plain},
          {"median_stray_ink_outside_silhouette_plain", m.stray_outside_plain},
          {"median_synthesis_ms", m.synth_ms}};
}

double median_paper_outside(const std::vector<PhotoRow>& prows, const std::function<bool(const PhotoRow&)>& take) {
  std::vector<double> v;
  for (const PhotoRow& p : prows)
    if (take(p) && p.plain_background) v.push_back(p.paper_outside_share);
  return median(v);
}

std::string table(const std::vector<Variant>& variants, const std::vector<PhotoRow>& prows,
                  const std::function<bool(const PhotoRow&)>& take, nlohmann::json& out) {
  std::vector<double> paper_s, paper_short, paper_out;
  for (const PhotoRow& p : prows)
    if (take(p)) {
      paper_s.push_back(p.paper.on_arm_s), paper_short.push_back(p.paper.short_share);
      if (p.plain_background) paper_out.push_back(p.paper_outside_share);
    }
  std::ostringstream md;
  md << "| synthesizer | F | ink ×paper | length ×paper | strokes ×paper | time on arm ×paper | on arm s | pen-down in "
        "strokes < 3 mm | ink outside silhouette (plain backgrounds) | of it, away from the paper's lines | synthesis "
        "ms |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  md << "| the paper's sketches | 1 | 1 | 1 | 1 | 1 | " << fmt(median(paper_s)) << " | "
     << fmt(100 * median(paper_short)) << " % | " << fmt(100 * median(paper_out), 2) << " % (" << paper_out.size()
     << ") | 0 % | – |\n";
  out = nlohmann::json::object();
  out["paper"] = {{"median_on_arm_s", median(paper_s)},
                  {"median_short_stroke_share", median(paper_short)},
                  {"median_ink_outside_silhouette_plain", median(paper_out)}};
  for (const Variant& v : variants) {
    const Medians m = medians_of(v, prows, take);
    md << "| " << v.name << ": " << v.description << " | " << fmt(m.f, 3) << " | " << fmt(m.ink, 2) << " | "
       << fmt(m.length, 2) << " | " << fmt(m.strokes, 2) << " | " << fmt(m.time, 2) << " | " << fmt(m.on_arm_s) << " | "
       << fmt(100 * m.short_share) << " % | " << fmt(100 * m.outside_plain, 2) << " % (" << m.plain << ") | "
       << fmt(100 * m.stray_outside_plain, 2) << " % | " << fmt(m.synth_ms, 0) << " |\n";
    out[v.name] = medians_json(m);
  }
  return md.str();
}

// The per-photo values of one part (or band, or the whole) over the photos `take` accepts: F where
// either sketch draws there, recall where the paper does, precision where we do, and the part's share
// of each side's line pixels.
struct PartColumn {
  std::vector<double> f, recall, precision, paper_share, ours_share;
};

PartColumn part_column(const std::vector<PhotoRow>& prows, const std::function<bool(const PhotoRow&)>& take,
                       const std::function<const LineCounts&(const SketchPartsAgreement&)>& pick) {
  PartColumn c;
  for (const PhotoRow& p : prows) {
    if (!take(p) || !p.parts) continue;
    const LineCounts& k = pick(*p.parts);
    const LineCounts& whole = p.parts->whole;
    if (!k.empty()) c.f.push_back(k.f());
    if (k.reference_px > 0) c.recall.push_back(k.recall());
    if (k.ours_px > 0) c.precision.push_back(k.precision());
    c.paper_share.push_back(whole.reference_px > 0 ? double(k.reference_px) / whole.reference_px : 0.0);
    c.ours_share.push_back(whole.ours_px > 0 ? double(k.ours_px) / whole.ours_px : 0.0);
  }
  return c;
}

struct PartsSummary {
  double hair_f = 0, paper_on_background = 0, ours_hair_short = 0, paper_hair_short = 0, hair_short_ratio = 0;
  int fragmentation_photos = 0;
};

// The part-by-part table (issue 38) of the last variant, with the backdrop and fragmentation lines.
std::string parts_table(const std::vector<PhotoRow>& prows, const std::function<bool(const PhotoRow&)>& take,
                        const std::string& variant, nlohmann::json& out, PartsSummary& summary) {
  std::ostringstream md;
  md << "Part by part, " << variant
     << " against the paper's sketch (both as centre lines in our frame, the paper's registered into it; parts from "
        "our face parsing, vision/sketch_parts.hpp; medians of per-photo values; F over the photos where either "
        "sketch draws the part):\n\n"
     << "| part | photos | F | recall | precision | share of the paper's lines | share of ours |\n"
     << "|---|---|---|---|---|---|---|\n";
  out = nlohmann::json::object();
  auto row = [&](const std::string& name, const PartColumn& c) {
    md << "| " << name << " | " << c.f.size() << " | " << fmt(median(c.f), 3) << " | " << fmt(median(c.recall), 3)
       << " | " << fmt(median(c.precision), 3) << " | " << fmt(100 * median(c.paper_share), 1) << " % | "
       << fmt(100 * median(c.ours_share), 1) << " % |\n";
    out[name] = {{"photos", c.f.size()},
                 {"median_f", median(c.f)},
                 {"median_recall", median(c.recall)},
                 {"median_precision", median(c.precision)},
                 {"median_paper_share", median(c.paper_share)},
                 {"median_ours_share", median(c.ours_share)}};
  };
  for (int k = 0; k < kSketchPartCount; ++k) {
    const PartColumn c = part_column(
        prows, take, [k](const SketchPartsAgreement& a) -> const LineCounts& { return a.parts[std::size_t(k)]; });
    row(sketch_part_name(SketchPart(k)), c);
    if (SketchPart(k) == SketchPart::Hair) summary.hair_f = median(c.f);
  }
  for (int k = 0; k < kFrameBandCount; ++k)
    row(std::string("band: ") + frame_band_name(FrameBand(k)) +
            (k == 0   ? " 30 %"
             : k == 1 ? " 30–70 %"
                      : " 70–100 %"),
        part_column(prows, take,
                    [k](const SketchPartsAgreement& a) -> const LineCounts& { return a.bands[std::size_t(k)]; }));
  row("whole (our frame)",
      part_column(prows, take, [](const SketchPartsAgreement& a) -> const LineCounts& { return a.whole; }));
  std::vector<double> on_bg, ours_short, paper_short, short_ratio, ours_half, paper_half;
  for (const PhotoRow& p : prows) {
    if (!take(p) || !p.parts) continue;
    on_bg.push_back(p.parts->reference_on_background_share);
    if (p.parts->ours_hair_short_share >= 0) ours_short.push_back(p.parts->ours_hair_short_share);
    if (p.parts->reference_hair_short_share >= 0) paper_short.push_back(p.parts->reference_hair_short_share);
    if (p.parts->ours_hair_half_length_mm >= 0) ours_half.push_back(p.parts->ours_hair_half_length_mm);
    if (p.parts->reference_hair_half_length_mm >= 0) paper_half.push_back(p.parts->reference_hair_half_length_mm);
    if (p.parts->ours_hair_short_share >= 0 && p.parts->reference_hair_short_share > 0)
      short_ratio.push_back(p.parts->ours_hair_short_share / p.parts->reference_hair_short_share);
  }
  summary.paper_on_background = median(on_bg);
  summary.ours_hair_short = median(ours_short), summary.paper_hair_short = median(paper_short);
  summary.hair_short_ratio = median(short_ratio);
  summary.fragmentation_photos = int(short_ratio.size());
  md << "\nThe paper's lines where our parsing says background (farther than 3 px from the person): "
     << fmt(100 * summary.paper_on_background, 2)
     << " % (median). In the hair, the share of the centre-line length in "
        "pieces under "
     << fmt(kShortPieceMm, 0) << " mm: ours " << fmt(100 * summary.ours_hair_short, 1) << " %, the paper's "
     << fmt(100 * summary.paper_hair_short, 1)
     << " % (medians); ours over the paper's, per photo: " << fmt(summary.hair_short_ratio, 2) << " × (median of "
     << summary.fragmentation_photos
     << " photos whose paper sketch has short hair pieces). Half the hair's line length lies in pieces of at least "
     << fmt(median(ours_half), 1) << " mm in ours, " << fmt(median(paper_half), 1)
     << " mm in the paper's (medians: the longer, the less fragmented).\n\n";
  out["paper_ink_on_our_background"] = summary.paper_on_background;
  out["hair_half_length_piece_mm"] = {{"ours", median(ours_half)}, {"paper", median(paper_half)}};
  out["hair_short_piece_share"] = {{"ours", summary.ours_hair_short},
                                   {"paper", summary.paper_hair_short},
                                   {"median_ratio", summary.hair_short_ratio},
                                   {"photos", summary.fragmentation_photos}};
  return md.str();
}

// Both tables (held-out quarter first), the targets of issue 19 for the last variant, and the notes.
std::string report(const std::vector<Variant>& variants, const std::vector<PhotoRow>& prows,
                   const std::vector<Photo>& photos, bool validation, nlohmann::json& summary) {
  std::ostringstream md;
  const auto held = [](const PhotoRow& p) { return p.held_out; };
  const auto every = [](const PhotoRow&) { return true; };
  const int n_held = int(std::count_if(prows.begin(), prows.end(), held));
  summary = nlohmann::json::object();
  if (n_held > 0)
    md << "## Held-out quarter (" << n_held << " photos no training saw)\n\n"
       << table(variants, prows, held, summary["held_out"]) << "\n";
  if (n_held > 0) {
    const Medians m = medians_of(variants.back(), prows, held);
    md << "Targets (issue 19), " << variants.back().name << " on the held-out quarter:\n\n"
       << target_line("line F against the paper's sketch", m.f, 0.68, true, 3) << "\n"
       << target_line("centre-line length × the paper's", m.length, 1.15, false, 2) << "\n"
       << target_line("strokes × the paper's", m.strokes, 1.3, false, 2) << "\n"
       << target_line("drawing time on the arm × the paper's sketch", m.time, 1.15, false, 2) << "\n"
       << target_line("ink outside the silhouette on plain backgrounds, %", 100 * m.outside_plain, 1.0, false, 2)
       << "\n"
       << "- of it, farther than 3 px from the paper's own lines (what the paper does not draw), %: "
       << fmt(100 * m.stray_outside_plain, 2) << " (the paper's sketches have "
       << fmt(100 * median_paper_outside(prows, held), 2) << " % of their ink outside the same silhouette)\n\n";
    PartsSummary ps;
    md << parts_table(prows, held, variants.back().name, summary["held_out_parts"], ps);
    md << "Targets (issue 38), " << variants.back().name << " on the held-out quarter:\n\n"
       << target_line("line F against the paper's sketch", m.f, 0.72, true, 3) << "\n"
       << target_line("hair part F", ps.hair_f, 0.60, true, 3) << "\n"
       << target_line("the paper's lines on our background, %", 100 * ps.paper_on_background, 2.0, false, 2) << "\n"
       << target_line("hair pieces under 5 mm, × the paper's share", ps.hair_short_ratio, 1.2, false, 2) << "\n"
       << target_line("strokes × the paper's", m.strokes, 1.25, false, 2) << "\n"
       << target_line("drawing time on the arm × the paper's sketch", m.time, 1.05, false, 2) << "\n"
       << "- synthesis ≤ 1 s in a cold `draw`, segmentation included: measured by bench_cold_draw "
          "(benchmarks/results/cold_draw.md, its sketch stages); here the synthesis alone takes "
       << fmt(m.synth_ms, 0) << " ms (median, warm)\n\n";
  }
  PartsSummary unused;
  if (n_held == 0 && validation)
    md << "## Validation photos (" << prows.size() << " tuning photos the validation split keeps from training)\n\n"
       << table(variants, prows, every, summary["validation"]) << "\n"
       << parts_table(prows, every, variants.back().name, summary["validation_parts"], unused);
  else if (n_held == 0)
    md << "## Tuning split (" << prows.size() << " photos, none held out)\n\n"
       << table(variants, prows, every, summary["tuning"]) << "\n"
       << parts_table(prows, every, variants.back().name, summary["tuning_parts"], unused);
  else if (int(prows.size()) > n_held)
    md << "## All " << prows.size() << " photos\n\n" << table(variants, prows, every, summary["all"]) << "\n";
  const auto in_set = [&](bool aligned) {
    return std::count_if(photos.begin(), photos.end(), [&](const Photo& p) { return p.aligned_set == aligned; });
  };
  md << photos.size() << " photos (" << in_set(true) << " aligned by the paper, " << in_set(false)
     << " in the photo's framing). Medians of per-photo values; ×paper is ours over the paper's sketch of the same "
        "photo. F: centre lines at 3 px after an "
        "affine ECC registration of our sketch onto the paper's. Length, strokes and time: both sketches binarized and "
        "planned by the same planner "
        "(uArm Swift Pro V4, defaults), time on the arm by the firmware model with the board's CPU. Short strokes: "
        "under "
     << kShortStrokeMm
     << " mm. Ink outside the silhouette: sketch pixels beyond every parsed class but the background grown by "
     << kSilhouetteGrowPx
     << " px, on the photos whose background was kept (plain); the paper's row registers the paper's sketch into our "
        "frame (the inverse of the "
        "full model's registration), so it shows how much of a good drawing that silhouette misses; \"away from the "
        "paper's lines\": the part of "
        "our ink outside the silhouette with none of the paper's ink within 3 px (the paper's sketch registered into "
        "each variant's frame), so "
        "the hair and shoulders the paper also draws are not counted. Style of the AdaIN rows: the moments of the "
        "paper's training-split sketches.\n";
  return md.str();
}

// One row of the per-part grid: photo | where each line went (black: both draw it; red: the paper's,
// missed; blue: ours, stray) | the hair, face outline, eyes and mouth cropped from it, each with its F.
cv::Mat part_grid_row(const PhotoRow& p) {
  std::vector<cv::Mat> cells = {p.photo_cell.clone(),
                                labelled(cell(p.parts->overlay, 240), "whole F " + fmt(p.parts->whole.f(), 2))};
  for (SketchPart part : {SketchPart::Hair, SketchPart::FaceOutline, SketchPart::Eyes, SketchPart::Mouth}) {
    const cv::Rect box = p.part_boxes[std::size_t(part)];
    const LineCounts& c = p.parts->parts[std::size_t(part)];
    if (box.area() == 0) {
      cells.push_back(labelled(cell(cv::Mat(8, 6, CV_8UC3, cv::Scalar::all(255)), 240),
                               std::string("no ") + sketch_part_name(part)));
      continue;
    }
    const cv::Rect padded = cv::Rect(box.x - 8, box.y - 8, box.width + 16, box.height + 16) &
                            cv::Rect(0, 0, p.parts->overlay.cols, p.parts->overlay.rows);
    cells.push_back(labelled(cell(p.parts->overlay(padded), 240),
                             std::string(sketch_part_name(part)) + (c.empty() ? " -" : " F " + fmt(c.f(), 2))));
  }
  cv::Mat r;
  cv::hconcat(cells, r);
  return r;
}

// The held-out quarter's record of looks (--looks FILE): every run that measured it, appended, after
// how many committed runs there were before the record was kept (its "before_record", written by hand
// from the history when the record began). Returns the line the report ends with.
std::string record_look(const std::string& path, int held_photos, int variants) {
  nlohmann::json j;
  if (fs::exists(path)) {
    try {
      std::ifstream in(path);
      j = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw std::runtime_error("--looks '" + path + "': " + e.what());
    }
  } else {
    j = {{"before_record", {{"committed_runs", 0}}}, {"looks", nlohmann::json::array()}};
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["looks"].push_back({{"date", date}, {"held_out_photos", held_photos}, {"variants", variants}});
  if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path());
  std::ofstream f(path);
  f << j.dump(1) << "\n";
  if (!f) throw std::runtime_error("--looks '" + path + "': cannot be written");
  const int before = j["before_record"].value("committed_runs", 0), since = int(j["looks"].size());
  return "The held-out quarter has been looked at " + std::to_string(before + since) +
         " times: " + std::to_string(before) + " committed runs before the record was kept (" + path + "), and " +
         std::to_string(since) + " measured since, this one included.\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Synthesis benchmark against the AiSketcher paper's sketches"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out, ablations,
              grid;
  std::string split_path = std::string(AISKETCH_BENCH_DATA_DIR) + "/splits/aisketcher.json", validation_path;
  std::vector<std::string> models, full_settings;
  std::string grid_variant = "full", full_decoder, part_grid, looks;
  int limit = 0, threads = 2, grid_photos = 12;
  bool held_out_only = false, tuning_only = false, xdog = true, json_out = false, post_ablation = false;
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here (and a .json beside it)");
  app.add_option("--grid", grid,
                 "Write the picture grid of held-out photos here: photo | paper | ours (the --grid-variant) | our "
                 "planned drawing");
  app.add_option("--grid-variant", grid_variant, "Whose sketches the grid shows (default: the full model)");
  app.add_option("--part-grid", part_grid,
                 "Write the per-part grid of held-out photos here: photo | where the full model's lines agree with "
                 "the paper's | its hair, face outline, eyes and mouth");
  app.add_option("--looks", looks,
                 "The held-out quarter's record of looks (JSON): a run that measures held-out photos appends to it "
                 "and the report says how often the quarter has been looked at");
  app.add_option("--grid-photos", grid_photos)->capture_default_str();
  app.add_option("--ablations", ablations,
                 "Folder with the ablation decoders: base, consistency, global, compositional (.safetensors, or "
                 "training runs with model.safetensors)");
  app.add_option("--full-decoder", full_decoder,
                 "The full model's (and --post-ablation rows') decoder instead of the committed one");
  app.add_option(
      "--model", models,
      "Also measure this decoder (NAME=PATH or PATH), with the full model's brows and post-processing; repeatable");
  app.add_option("--split", split_path, "The held-out split")->capture_default_str();
  auto* held_flag = app.add_flag("--held-out-only", held_out_only, "Measure only the held-out quarter");
  app.add_flag("--tuning-only", tuning_only, "Measure only the photos outside the held-out quarter (to tune on)")
      ->excludes(held_flag);
  app.add_option("--validation-split", validation_path,
                 "Measure only the tuning photos this split also holds out (e.g. "
                 "data/splits/aisketcher_validation.json), for decoders trained with it")
      ->excludes(held_flag);
  app.add_flag("!--no-xdog", xdog, "Skip the classical synthesizer");
  app.add_flag("--post-ablation", post_ablation,
               "Also measure the full model without the padding fill, without the filled-eye redraw, without dropping "
               "ink beside the person or texture dashes, and with the other brows");
  app.add_option("--full-option", full_settings,
                 "Run the full model with this post-processing setting, KEY=VALUE: threshold, min-speck, "
                 "texture-dashes, padding-fill, eye-redraw, drop-background-ink, brows, segmentation (every variant's "
                 "front-end; repeatable; for sweeps on "
                 "--tuning-only or --validation-split)");
  app.add_option("--limit", limit, "Use at most this many photos of each set (0: all)");
  app.add_option("--threads", threads)->capture_default_str();
  app.add_flag("--json", json_out, "Print the summary as JSON instead of Markdown");
  CLI11_PARSE(app, argc, argv);
  reuse_freed_memory();

  HeldOutSplit split, validation;
  try {
    split = HeldOutSplit::load(split_path);
    if (!validation_path.empty()) validation = HeldOutSplit::load(validation_path);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  const std::vector<Photo> all = corpus(shared);
  if (all.empty()) {
    std::cerr << "error: no AiSketcher photos under '" << shared << "/corpus/aisketcher'" << std::endl;
    return 2;
  }
  if (!validation_path.empty())
    for (const Photo& p : all)
      if (split.held_out(p.photo) && !validation.held_out(p.photo)) {
        std::cerr << "error: --validation-split '" << validation_path << "' does not hold out "
                  << p.photo.filename().string()
                  << ", which --split holds out: a decoder trained with it has seen the held-out quarter" << std::endl;
        return 2;
      }
  const std::vector<Photo> photos = take_photos(all, limit, split, held_out_only, tuning_only, validation);
  if (photos.empty()) {
    std::cerr << "error: no photo is left to measure (check --validation-split and --limit)" << std::endl;
    return 2;
  }
  std::vector<std::string> style_sketches;
  for (const Photo& p : all)
    if (!split.held_out(p.paper)) style_sketches.push_back(p.paper.string());
  std::vector<Variant> variants;
  try {
    variants = load_variants(ablations, models, style_sketches, threads, xdog, post_ablation,
                             full_options(full_settings), full_decoder);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return 2;
  }
  if (std::none_of(variants.begin(), variants.end(), [&](const Variant& v) { return v.name == grid_variant; }))
    grid_variant = variants.back().name;

  PlanOptions plan_options;
  plan_options.profile = load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  std::vector<PhotoRow> prows;
  std::vector<cv::Mat> grid_rows;
  nlohmann::json per_photo = nlohmann::json::array();
  const bool any_held =
      std::any_of(photos.begin(), photos.end(), [&](const Photo& p) { return split.held_out(p.photo); });
  for (std::size_t i = 0; i < photos.size(); ++i) {
    const bool held = split.held_out(photos[i].photo);
    std::cerr << "[" << i + 1 << "/" << photos.size() << "] " << photos[i].photo.filename().string()
              << (held ? " (held out)" : "") << std::endl;
    std::vector<cv::Mat> cells;
    PhotoRow prow;
    // The per-part grid shows held-out photos, or those measured when none is (validation, tuning).
    const bool part_picture = held || !any_held;
    per_photo.push_back(
        measure_photo(photos[i], held, variants, grid_variant, plan_options, prow, cells, part_picture));
    prows.push_back(prow);
    if (held && cells.size() == 4 && int(grid_rows.size()) < grid_photos) {
      cv::Mat r;
      cv::hconcat(cells, r);
      grid_rows.push_back(r);
    }
  }

  nlohmann::json summary;
  std::string md = report(variants, prows, photos, !validation_path.empty(), summary);
  const int n_held = int(std::count_if(prows.begin(), prows.end(), [](const PhotoRow& p) { return p.held_out; }));
  if (!looks.empty() && n_held > 0) {
    try {
      md += "\n" + record_look(looks, n_held, int(variants.size()));
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << std::endl;
      return 2;
    }
  }
  if (json_out)
    std::cout << summary.dump(1) << "\n";
  else
    std::cout << md;
  if (!out.empty()) {
    if (fs::path(out).has_parent_path()) fs::create_directories(fs::path(out).parent_path());
    std::ofstream(out) << md;
    std::ofstream(fs::path(out).replace_extension(".json"))
        << nlohmann::json{{"summary", summary}, {"photos", per_photo}}.dump(1) << "\n";
  }
  if (!part_grid.empty()) {
    std::vector<cv::Mat> rows;
    for (const PhotoRow& p : prows)
      if (p.parts && !p.parts->overlay.empty() && int(rows.size()) < grid_photos) rows.push_back(part_grid_row(p));
    if (!rows.empty()) {
      cv::Mat g;
      cv::vconcat(rows, g);
      if (fs::path(part_grid).has_parent_path()) fs::create_directories(fs::path(part_grid).parent_path());
      cv::imwrite(part_grid, g, {cv::IMWRITE_JPEG_QUALITY, 80});
    }
  }
  if (!grid.empty() && !grid_rows.empty()) {
    cv::Mat g;
    cv::vconcat(grid_rows, g);
    if (fs::path(grid).has_parent_path()) fs::create_directories(fs::path(grid).parent_path());
    cv::imwrite(grid, g, {cv::IMWRITE_JPEG_QUALITY, 80});
  }
  return 0;
}
