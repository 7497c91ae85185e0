#include "apps/pipeline/portrait_outputs.hpp"

#include "core/named_enum.hpp"

#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/plan_outputs.hpp"
#include "core/input_error.hpp"
#include "apps/pipeline/model_paths.hpp"
#include "apps/pipeline/deferred_networks.hpp"
#include "apps/pipeline/synthesis_module.hpp"
#include "vision/dnn/dnn_adain_synthesizer.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace aisketch {

const std::vector<std::string>& synth_choice_names() {
  static const std::vector<std::string> names{"auto", "adain", "xdog"};
  return names;
}
SynthChoice parse_synth_flag(const std::string& name) {
  return parse_named<SynthChoice, InputError>(name, synth_choice_names(), "--synth");
}

const std::vector<std::string>& synthesis_runtime_names() {
  static const std::vector<std::string> names{"onednn", "libtorch"};
  return names;
}
SynthesisRuntime parse_synthesis_runtime(const std::string& name) {
  return parse_named<SynthesisRuntime, InputError>(name, synthesis_runtime_names(), "--synthesis-runtime");
}

void add_portrait_flags(CLI::App* cmd, PortraitFlags& f) {
  cmd->add_option("--synth", f.synth,
                  "Sketch synthesizer: adain (the trained network), xdog (classical flow-guided DoG) or auto (adain "
                  "when its weights are found)")
      ->capture_default_str();
  cmd->add_option("--synthesis-runtime", f.synthesis_runtime,
                  "What runs the adain network: onednn (oneDNN's CPU kernels; starts in milliseconds) or libtorch "
                  "(the training runtime); the same weights and, within rounding, the same sketch")
      ->check(CLI::IsMember(synthesis_runtime_names()))
      ->capture_default_str();
  cmd->add_option("--style", f.styles,
                  "Sketch image(s) whose style the adain synthesizer copies (default: the model's three styles)");
  cmd->add_option("--hair-style", f.hair_style,
                  "Style fusion: every candidate's hair from this style (a sketch image, or a style number, 1-based)");
  cmd->add_option(
      "--encoder", f.encoder,
      "VGG encoder weights for adain (default: $AISKETCH_ENCODER, ~/.cache/aisketch/models, ../shared/models)");
  cmd->add_option("--model", f.model, "AdaIN decoder weights (default: data/models/adain_sketch.safetensors)");
  cmd->add_option("--brows", f.brows,
                  "Local eyebrow network weights (default: data/models/eyebrow_pix2pix.safetensors)");
  cmd->add_option(
         "--brows-from", f.brows_from,
         "photo (filled shapes from the photo's dark brow hair, as the paper draws brows), network (the local eyebrow "
         "network's, thinned to lines) or global (as the synthesizer drew them); a brow not found stays global")
      ->check(CLI::IsMember(brow_source_names()))
      ->capture_default_str();
  cmd->add_flag("!--no-local-brows", f.local_brows, "The same as --brows-from global");
  cmd->add_option("--eyes-from", f.eyes_from,
                  "photo (an almond outline with the iris filled in, found in the photo, as the paper draws eyes) or "
                  "network (as the synthesizer drew them); a closed eye stays as drawn")
      ->check(CLI::IsMember(eye_source_names()))
      ->capture_default_str();
  cmd->add_option("--mouth-from", f.mouth_from,
                  "line (one bold line where closed lips meet, along the landmarks, as the paper draws it) or network "
                  "(as the synthesizer drew it); an open mouth stays as drawn")
      ->check(CLI::IsMember(mouth_source_names()))
      ->capture_default_str();
  cmd->add_option("--hair-from", f.hair_from,
                  "The hair's inner lines: strands (long strands traced along the photo's hair between the network's "
                  "lines), traced (the network's inner hair lines replaced by strands; its outline kept) or network")
      ->check(CLI::IsMember(hair_source_names()))
      ->capture_default_str();
  cmd->add_option("--landmarks-model", f.landmarks_model, "dlib 68-landmark model (libdlib-data)")
      ->capture_default_str();
  cmd->add_option(
         "--background", f.background,
         "Around the person: keep (as photographed), remove (white), or auto (remove only a cluttered background)")
      ->capture_default_str();
  cmd->add_option("--segmentation", f.segmentation,
                  "The person's silhouette (the backdrop's edge, hair against it): learned (MediaPipe's selfie "
                  "segmentation, data/models/mediapipe-selfie-segmentation) or grabcut (seeded by the face landmarks)")
      ->capture_default_str();
  cmd->add_option("--synth-scale", f.synth_scale,
                  "adain: enlarge the photo by this for synthesis (finer lines; time grows with its square)")
      ->check(CLI::Range(0.25, 4.0))
      ->capture_default_str();
  cmd->add_option("--sketch-threshold", f.sketch_threshold, "Binarization of the synthesized sketch (0..1)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--texture-dashes", f.texture_dash_px,
                  "Drop the dashes of hair and clothes texture up to this long, in aligned-face pixels (30: about 7 mm "
                  "drawn; 0: keep them)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--skin-dashes", f.skin_dash_px,
                  "Drop the dots and dashes on the skin and neck (stubble, pores) up to this long, in aligned-face "
                  "pixels (0: keep them)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
}

namespace {

bool is_number(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

const SynthesisPlugin& networks() {
  std::string why;
  const SynthesisPlugin* plugin = synthesis_module(&why);
  if (!plugin) throw std::runtime_error(why);
  return *plugin;
}

// w: the weights found (empty for --synth xdog, which looks for none). The network loads in the
// background unless a style file is given: those are read now, so that a bad one is refused before
// anything else runs, and the hair style's index is known.
std::unique_ptr<SketchSynthesizer> make_synthesizer(const PortraitFlags& f, const SynthesisWeights& w,
                                                    int* hair_index) {
  const bool hair_file = !f.hair_style.empty() && !is_number(f.hair_style);
  const SynthChoice choice = parse_synth_flag(f.synth);
  if (choice != SynthChoice::Xdog) {
    if (w.adain_ready()) {
      AdainSynthesizerOptions o;
      o.encoder_path = w.encoder, o.model_path = w.model, o.style_images = f.styles, o.scale = f.synth_scale;
      const bool libtorch = parse_synthesis_runtime(f.synthesis_runtime) == SynthesisRuntime::Libtorch;
      if (!f.styles.empty() || hair_file) {
        int added = -1;
        std::unique_ptr<SketchSynthesizer> s;
        if (libtorch) {
          s = networks().load_adain(o, hair_file ? f.hair_style : std::string(), &added);
        } else {
          auto d = DnnAdainSynthesizer::load(o);
          if (hair_file) added = d->add_style(f.hair_style);
          s = std::move(d);
        }
        if (hair_file) *hair_index = added + 1;
        return s;
      }
      if (libtorch)
        return std::make_unique<DeferredSynthesizer>("adain", "libtorch",
                                                     [o] { return networks().load_adain(o, {}, nullptr); });
      return std::make_unique<DeferredSynthesizer>("adain", "onednn", [o] { return DnnAdainSynthesizer::load(o); });
    }
    if (choice == SynthChoice::Adain) throw InputError("--synth adain: " + w.missing);
    warn_once("warning: " + w.missing +
              "; using the classical xdog synthesizer (the encoder belongs in data/models/cd-vgg19-16x/, see "
              "data/models/README.md)");
  }
  if (!f.styles.empty() || hair_file) throw InputError("--style and --hair-style FILE need the adain synthesizer");
  return std::make_unique<XdogSynthesizer>();
}

}  // namespace

std::unique_ptr<PortraitPipeline> make_portrait_pipeline(const PortraitFlags& f) {
  PortraitOptions options;
  options.detector.shape_predictor_path = f.landmarks_model;
  if (const std::string cache = cache_dir(); !cache.empty()) options.detector.model_cache_dir = cache + "/dlib";
  options.alternatives = f.alternatives;
  options.threshold = f.sketch_threshold;
  options.texture_dash_px = f.texture_dash_px;
  options.skin_dash_px = f.skin_dash_px;
  options.background = parse_background_mode(f.background);
  if (parse_person_segmentation(f.segmentation) == PersonSegmentation::Learned)
    options.person_segmentation_model = person_segmentation_model_path();
  options.brows = f.local_brows ? parse_brow_source(f.brows_from) : BrowSource::global;
  options.eyes = parse_eye_source(f.eyes_from);
  options.mouth = parse_mouth_source(f.mouth_from);
  options.hair = parse_hair_source(f.hair_from);
  const SynthesisWeights w = parse_synth_flag(f.synth) == SynthChoice::Xdog
                                 ? SynthesisWeights{}
                                 : find_synthesis_weights(f.encoder, f.model, f.brows);
  int hair = is_number(f.hair_style) ? std::stoi(f.hair_style.substr(0, 6)) : 0;
  std::unique_ptr<SketchSynthesizer> synth = make_synthesizer(f, w, &hair);
  options.hair_style = hair;
  const auto* deferred = dynamic_cast<const DeferredSynthesizer*>(synth.get());
  auto pipeline = std::make_unique<PortraitPipeline>(options, std::move(synth));  // starts the face models' loaders
  if (deferred) deferred->start();
  if (options.brows == BrowSource::network && pipeline->synthesizer().name() == "adain" && !w.brows.empty()) {
    const std::string brows = w.brows;
    auto sketcher = std::make_unique<DeferredBrowSketcher>([brows] { return networks().load_brows(brows); });
    sketcher->start();
    pipeline->set_brow_sketcher(std::move(sketcher));
  }
  return pipeline;
}

const PortraitPipeline& default_portrait_pipeline() {
  static const std::unique_ptr<PortraitPipeline> pipeline = make_portrait_pipeline(PortraitFlags{});
  return *pipeline;
}

std::vector<std::pair<std::string, std::string>> portrait_files(const PortraitResult& r) {
  std::vector<std::pair<std::string, std::string>> files;
  auto put = [&](const std::string& name, const cv::Mat& img) { files.emplace_back(name, png_bytes(img)); };
  put("aligned.png", r.aligned);
  if (!r.universal) {
    put("parsing.png", colorize_parsing(r.classes));
    put("parsing_classes.png", r.classes);
    put("sparsity_mask.png", r.sparsity);
    // What synthesis saw is the aligned crop itself where the background was kept: its bytes again.
    const bool same = r.portrait.data == r.aligned.data && r.portrait.size() == r.aligned.size() &&
                      r.portrait.type() == r.aligned.type() && r.portrait.step == r.aligned.step;
    if (same)
      files.emplace_back("portrait.png", files.front().second);
    else
      put("portrait.png", r.portrait);
  }
  for (std::size_t i = 0; i < r.candidates.size(); ++i)
    put("sketch_" + std::to_string(i + 1) + ".png", r.candidates[i].sketch);
  return files;
}

std::vector<std::string> write_portrait_files(OutputDir& out,
                                              const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> names;
  for (const auto& [name, bytes] : files) {
    out.write(name, bytes);
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> write_portrait_files(OutputDir& out, const PortraitResult& r) {
  return write_portrait_files(out, portrait_files(r));
}

nlohmann::json portrait_report(const std::string& photo, const PortraitPipeline& pipeline, const PortraitResult& r) {
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& c = r.candidates[i];
    const double ink = 1.0 - double(cv::countNonZero(c.sketch)) / double(c.sketch.total());
    candidates.push_back({{"file", "sketch_" + std::to_string(i + 1) + ".png"},
                          {"style", c.style},
                          {"ink_fraction", ink},
                          {"eyeballs_renewed", c.eyeballs_renewed},
                          {"eyes_opened", c.eyes_opened},
                          {"eyes_from_photo", c.eyes_from_photo},
                          {"mouth_line", c.mouth_line},
                          {"hair_strands", c.hair_strands.strands},
                          {"background_strokes_dropped", c.background_strokes_dropped},
                          {"texture_dashes_dropped", c.texture_dashes_dropped},
                          {"skin_dashes_dropped", c.skin_dashes_dropped},
                          {"outside_photo_ink_dropped_px", c.outside_ink_dropped_px},
                          {"specks_removed", c.specks_removed},
                          {"brows_replaced", c.brows_replaced}});
  }
  nlohmann::json j = {
      {"photo", photo},
      {"synthesizer", pipeline.synthesizer().name()},
      {"synthesis_runtime", pipeline.synthesizer().runtime()},
      {"path", r.universal ? "universal" : "face"},
      {"aligned_size", {r.aligned.cols, r.aligned.rows}},
      {"background", {{"removed", r.background_removed}, {"clutter", r.background_clutter}}},
      {"padding_filled_px", r.padding_filled_px},
      {"beyond_photo_px", r.outside_photo.empty() ? 0 : cv::countNonZero(r.outside_photo)},
      {"brows_from", to_string(pipeline.options().brows)},
      {"eyes_from", to_string(pipeline.options().eyes)},
      {"mouth_from", to_string(pipeline.options().mouth)},
      {"hair_from", to_string(pipeline.options().hair)},
      {"segmentation", person_segmentation_name(pipeline.options().parser.segmenter ? PersonSegmentation::Learned
                                                                                    : PersonSegmentation::GrabCut)},
      {"candidates", candidates},
      {"runtime_ms",
       {{"detect", r.timings.detect_ms},
        {"align", r.timings.align_ms},
        {"parse", r.timings.parse_ms},
        {"masks", r.timings.masks_ms},
        {"synthesis", r.timings.synthesis_ms},
        {"post", r.timings.post_ms}}}};
  if (r.landmarks) {
    const auto& b = r.landmarks->box;
    const cv::Point2d e1 = r.landmarks->first_eye(), e2 = r.landmarks->second_eye();
    j["face"] = {{"box", {b.x, b.y, b.width, b.height}}, {"eyes", {{e1.x, e1.y}, {e2.x, e2.y}}}};
  }
  return j;
}

}  // namespace aisketch
