#include "apps/portrait_outputs.hpp"

#include "apps/plan_outputs.hpp"
#include "core/input_error.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace aisketch {

void add_portrait_flags(CLI::App* cmd, PortraitFlags& f) {
  cmd->add_option("--synth", f.synth, "Sketch synthesizer: xdog (classical flow-guided DoG, no weights)")->capture_default_str();
  cmd->add_option("--landmarks-model", f.landmarks_model, "dlib 68-landmark model (libdlib-data)")->capture_default_str();
  cmd->add_option("--hair-style", f.hair_style, "Style fusion: take every candidate's hair from this style (1-based; 0: none)")->capture_default_str();
  cmd->add_option("--sketch-threshold", f.sketch_threshold, "Binarization of the synthesized sketch (0..1)")->check(CLI::Range(0.0, 1.0))->capture_default_str();
}

std::unique_ptr<PortraitPipeline> make_portrait_pipeline(const PortraitFlags& f) {
  if (f.synth != "xdog") throw InputError("--synth must be 'xdog' (the neural synthesizer is not built yet), not '" + f.synth + "'");
  PortraitOptions options;
  options.detector.shape_predictor_path = f.landmarks_model;
  options.alternatives = f.alternatives;
  options.threshold = f.sketch_threshold;
  options.hair_style = f.hair_style;
  return std::make_unique<PortraitPipeline>(options, std::make_unique<XdogSynthesizer>());
}

const PortraitPipeline& default_portrait_pipeline() {
  static const std::unique_ptr<PortraitPipeline> pipeline = make_portrait_pipeline(PortraitFlags{});
  return *pipeline;
}

std::vector<std::string> write_portrait_files(OutputDir& out, const PortraitResult& r) {
  std::vector<std::string> names;
  auto put = [&](const std::string& name, const cv::Mat& img) {
    out.write(name, png_bytes(img));
    names.push_back(name);
  };
  put("aligned.png", r.aligned);
  if (!r.universal) {
    put("parsing.png", colorize_parsing(r.classes));
    put("parsing_classes.png", r.classes);
    put("sparsity_mask.png", r.sparsity);
    put("portrait.png", r.portrait);
  }
  for (std::size_t i = 0; i < r.candidates.size(); ++i) put("sketch_" + std::to_string(i + 1) + ".png", r.candidates[i].sketch);
  return names;
}

nlohmann::json portrait_report(const std::string& photo, const PortraitPipeline& pipeline, const PortraitResult& r) {
  nlohmann::json candidates = nlohmann::json::array();
  for (std::size_t i = 0; i < r.candidates.size(); ++i) {
    const auto& c = r.candidates[i];
    const double ink = 1.0 - double(cv::countNonZero(c.sketch)) / double(c.sketch.total());
    candidates.push_back({{"file", "sketch_" + std::to_string(i + 1) + ".png"}, {"style", c.style}, {"ink_fraction", ink}, {"eyeballs_renewed", c.eyeballs_renewed}});
  }
  nlohmann::json j = {{"photo", photo},
                      {"synthesizer", pipeline.synthesizer().name()},
                      {"path", r.universal ? "universal" : "face"},
                      {"aligned_size", {r.aligned.cols, r.aligned.rows}},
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
