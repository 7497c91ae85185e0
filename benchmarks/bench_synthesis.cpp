// Synthesis benchmark against the AiSketcher paper's own sketches of the same photos
// (../shared/corpus/aisketcher with_preprocessing and without_preprocessing): line agreement (centre-line
// F-score at 3 px after an affine registration), ink ratio, stroke count and planned drawing time, and
// synthesis time, for the classical xdog synthesizer, the AdaIN ablations found under --ablations, and
// the full model (committed decoder, local brows, post-processing). Renders a picture grid.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "apps/pipeline/model_paths.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "benchmarks/report_format.hpp"
#include "io/image_file.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/sketch_agreement.hpp"
#include "vision/sketch_postprocess.hpp"
#include "vision/synthesis/adain_synthesizer.hpp"
#include "vision/synthesis/brow_synthesizer.hpp"
#include "vision/memory_reuse.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

struct Variant {
  std::string name, description;
  std::unique_ptr<PortraitPipeline> pipeline;
  std::vector<double> f, f_aligned, f_unaligned, ink_ratio, strokes, drawing_s, synth_ms;
};

struct Photo {
  fs::path photo, paper;
  bool aligned_set;
};

// Every NAME.jpg beside a NAME_final.jpg in the two folders, in natural order.
std::vector<Photo> corpus(const fs::path& shared) {
  std::vector<Photo> out;
  for (const auto& [dir, aligned] : {std::pair{"with_preprocessing", true}, std::pair{"without_preprocessing", false}}) {
    const fs::path base = shared / "corpus/aisketcher" / dir;
    if (!fs::is_directory(base)) continue;
    std::vector<Photo> set;
    for (const auto& e : fs::directory_iterator(base)) {
      const std::string stem = e.path().stem().string();
      const fs::path sketch = base / (stem + "_final.jpg");
      if (e.path().extension() == ".jpg" && stem.find("_final") == std::string::npos && fs::exists(sketch)) set.push_back({e.path(), sketch, aligned});
    }
    std::sort(set.begin(), set.end(), [](const Photo& x, const Photo& y) {
      const std::string a = x.photo.stem().string(), b = y.photo.stem().string();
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

double drawing_time(const cv::Mat& sketch, PlanOptions options, const std::string& name, double* strokes) {
  options.input = name;
  options.raster = sketch;
  const PlanOutcome o = run_plan_pipeline(options);
  *strokes = double(o.plan.strokes.size());
  return o.trajectory.samples.empty() ? 0.0 : o.trajectory.samples.back().t;
}

// At most `limit` photos of each set (0: all), in corpus order.
std::vector<Photo> take_photos(const std::vector<Photo>& all, int limit) {
  std::vector<Photo> photos;
  std::map<bool, int> taken;
  for (const Photo& p : all)
    if (limit == 0 || taken[p.aligned_set]++ < limit) photos.push_back(p);
  return photos;
}

// xdog, then the AdaIN ablations found under `ablations`, then the full model; AdaIN variants use the
// paper's own sketches as their style.
std::vector<Variant> load_variants(const std::string& ablations, const std::vector<std::string>& paper_sketches, int threads) {
  const SynthesisWeights w = find_synthesis_weights();
  std::vector<Variant> variants;
  auto adain = [&](const std::string& name, const std::string& description, const std::string& model, bool full) {
    AdainSynthesizerOptions o;
    o.encoder_path = w.encoder, o.model_path = model, o.model_styles = false, o.threads = threads;
    auto s = AdainSynthesizer::load(o);
    s->add_style("paper", paper_sketches);  // the paper's default style: the moments of its own sketches
    PortraitOptions po;
    po.renew_eyeballs = full;
    Variant v{name, description, std::make_unique<PortraitPipeline>(po, std::move(s)), {}, {}, {}, {}, {}, {}, {}};
    if (full && !w.brows.empty()) v.pipeline->set_brow_sketcher(BrowSynthesizer::load(w.brows));
    variants.push_back(std::move(v));
  };
  variants.push_back({"xdog", "classical flow-guided DoG, post-processed", std::make_unique<PortraitPipeline>(PortraitOptions{}, std::make_unique<XdogSynthesizer>()),
                      {}, {}, {}, {}, {}, {}, {}});
  if (!w.adain_ready()) {
    std::cerr << "warning: " << w.missing << "; only xdog is measured" << std::endl;
    return variants;
  }
  const std::pair<const char*, const char*> runs[] = {{"base", "AdaIN base (content + style)"},
                                                      {"consistency", "+ self-consistency"},
                                                      {"global", "+ global sparsity"},
                                                      {"compositional", "+ compositional sparsity"}};
  for (const auto& [dir, description] : runs) {
    // A committed decoder (DIR/base.safetensors) or a training run's export (DIR/base/model.safetensors).
    fs::path m = fs::path(ablations) / (std::string(dir) + ".safetensors");
    if (!fs::exists(m)) m = fs::path(ablations) / dir / "model.safetensors";
    if (!ablations.empty() && fs::exists(m)) adain(dir, description, m.string(), false);
    else if (!ablations.empty()) std::cerr << "warning: no '" << dir << "' ablation under '" << ablations << "'" << std::endl;
  }
  adain("full", "full model: committed decoder, local brows, post-processing", w.model, true);
  return variants;
}

// The paper's own sketches, measured the same way as the variants.
struct PaperColumn {
  std::vector<double> strokes, drawing_s, ink;
};

// Two starting guesses for registering a sketch of `pre` onto the paper's: the same framing as ours
// (scaled), or the photo's framing.
std::vector<cv::Matx23d> registration_guesses(const PortraitResult& pre, const cv::Mat& photo, const cv::Mat& paper) {
  const cv::Matx33d to_aligned(pre.to_aligned(0, 0), pre.to_aligned(0, 1), pre.to_aligned(0, 2), pre.to_aligned(1, 0), pre.to_aligned(1, 1),
                               pre.to_aligned(1, 2), 0, 0, 1);
  const double s_photo = double(paper.cols) / photo.cols, s_same = double(paper.cols) / pre.aligned.cols;
  const cv::Matx33d via_photo = cv::Matx33d(s_photo, 0, 0, 0, s_photo, 0, 0, 0, 1) * to_aligned.inv();
  return {cv::Matx23d(s_same, 0, 0, 0, s_same, 0),
          cv::Matx23d(via_photo(0, 0), via_photo(0, 1), via_photo(0, 2), via_photo(1, 0), via_photo(1, 1), via_photo(1, 2))};
}

// One photo through every variant: appends to each variant's columns and the paper's, returns the
// photo's JSON row and its grid cells (photo | paper | variants).
nlohmann::json measure_photo(const Photo& ph, std::vector<Variant>& variants, const PlanOptions& plan_options, bool plan, PaperColumn& paper_col,
                             std::vector<cv::Mat>& cells) {
  const cv::Mat photo = read_photo(ph.photo.string());
  const cv::Mat paper = binary_picture(read_image_file(ph.paper.string(), {kInputLimits.max_megapixels, false}), 0.5);
  const PortraitResult pre = variants[0].pipeline->preprocess(photo);
  nlohmann::json row = {{"photo", ph.photo.filename().string()}, {"universal", pre.universal}};
  if (plan) {
    double strokes = 0;
    paper_col.drawing_s.push_back(drawing_time(paper, plan_options, ph.paper.string(), &strokes));
    paper_col.strokes.push_back(strokes);
    row["paper"] = {{"strokes", strokes}, {"drawing_s", paper_col.drawing_s.back()}};
  }
  paper_col.ink.push_back(1.0 - cv::countNonZero(paper) / double(paper.total()));
  const std::vector<cv::Matx23d> guesses = registration_guesses(pre, photo, paper);
  cells = {cell(photo, 200), cell(paper, 200)};
  for (Variant& v : variants) {
    const PortraitResult r = v.pipeline->synthesize(pre);
    const cv::Mat& sketch = r.candidates[0].sketch;
    const SketchAgreement a = compare_sketches(sketch, paper, guesses);
    v.f.push_back(a.f);
    (ph.aligned_set ? v.f_aligned : v.f_unaligned).push_back(a.f);
    v.ink_ratio.push_back(a.ink_reference > 0 ? a.ink_ours / a.ink_reference : 0);
    v.synth_ms.push_back(r.timings.synthesis_ms);
    nlohmann::json vr = {{"f", a.f}, {"precision", a.precision}, {"recall", a.recall}, {"ecc", a.correlation}, {"ink", a.ink_ours},
                         {"ink_paper", a.ink_reference}, {"synthesis_ms", r.timings.synthesis_ms}};
    if (plan) {
      double strokes = 0;
      v.drawing_s.push_back(drawing_time(sketch, plan_options, ph.photo.string(), &strokes));
      v.strokes.push_back(strokes);
      vr["strokes"] = strokes, vr["drawing_s"] = v.drawing_s.back();
    }
    row[v.name] = vr;
    cells.push_back(cell(sketch, 200));
  }
  return row;
}

// The Markdown table of medians, and the same medians as JSON.
std::string summary_table(const std::vector<Variant>& variants, const PaperColumn& paper_col, const std::vector<Photo>& photos, bool plan,
                          nlohmann::json& summary) {
  std::ostringstream md;
  md << "| synthesizer | median F (all) | median F (aligned set) | median F (photo-framed set) | ink / paper's (median) | strokes (median) | drawing s (median) | synthesis ms (median) |\n";
  md << "|---|---|---|---|---|---|---|---|\n";
  md << "| the paper's sketches | 1 | 1 | 1 | 1 | " << (plan ? fmt(median(paper_col.strokes), 0) : "–") << " | "
     << (plan ? fmt(median(paper_col.drawing_s)) : "–") << " | – |\n";
  summary = nlohmann::json::object();
  for (const Variant& v : variants) {
    md << "| " << v.name << ": " << v.description << " | " << fmt(median(v.f), 3) << " | " << fmt(median(v.f_aligned), 3) << " | " << fmt(median(v.f_unaligned), 3)
       << " | " << fmt(median(v.ink_ratio), 2) << " | " << (plan ? fmt(median(v.strokes), 0) : "–") << " | " << (plan ? fmt(median(v.drawing_s)) : "–")
       << " | " << fmt(median(v.synth_ms), 0) << " |\n";
    summary[v.name] = {{"median_f", median(v.f)}, {"median_f_aligned", median(v.f_aligned)}, {"median_f_unaligned", median(v.f_unaligned)},
                       {"median_ink_ratio", median(v.ink_ratio)}, {"median_strokes", median(v.strokes)}, {"median_drawing_s", median(v.drawing_s)},
                       {"median_synthesis_ms", median(v.synth_ms)}};
  }
  const auto in_set = [&](bool aligned) { return std::count_if(photos.begin(), photos.end(), [&](const Photo& p) { return p.aligned_set == aligned; }); };
  md << "\n" << photos.size() << " photos (" << in_set(true) << " aligned by the paper, " << in_set(false)
     << " in the photo's framing); F: centre lines at 3 px after an affine ECC registration of our sketch onto the paper's; drawing time: our planner on each binarized sketch (uArm Swift Pro V4).\n";
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Synthesis benchmark against the AiSketcher paper's sketches"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out, ablations, grid;
  int limit = 0, threads = 2, grid_photos = 12;
  bool plan = true;
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here (and a .json beside it)");
  app.add_option("--grid", grid, "Write the picture grid (photo | paper | variants) here");
  app.add_option("--grid-photos", grid_photos)->capture_default_str();
  app.add_option("--ablations", ablations, "Folder with the ablation decoders: base, consistency, global, compositional (.safetensors, or training runs with model.safetensors)");
  app.add_option("--limit", limit, "Use at most this many photos of each set (0: all)");
  app.add_option("--threads", threads)->capture_default_str();
  app.add_flag("!--no-plan", plan, "Skip stroke counts and drawing times");
  CLI11_PARSE(app, argc, argv);
  reuse_freed_memory();

  const std::vector<Photo> all = corpus(shared);
  if (all.empty()) {
    std::cerr << "error: no AiSketcher photos under '" << shared << "/corpus/aisketcher'" << std::endl;
    return 2;
  }
  const std::vector<Photo> photos = take_photos(all, limit);
  std::vector<std::string> paper_sketches;
  for (const Photo& p : all) paper_sketches.push_back(p.paper.string());
  std::vector<Variant> variants = load_variants(ablations, paper_sketches, threads);

  PlanOptions plan_options;
  plan_options.profile = load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  PaperColumn paper_col;
  std::vector<cv::Mat> grid_rows;
  nlohmann::json per_photo = nlohmann::json::array();
  for (std::size_t i = 0; i < photos.size(); ++i) {
    std::cerr << "[" << i + 1 << "/" << photos.size() << "] " << photos[i].photo.filename().string() << std::endl;
    std::vector<cv::Mat> cells;
    per_photo.push_back(measure_photo(photos[i], variants, plan_options, plan, paper_col, cells));
    if (int(grid_rows.size()) < grid_photos && (i % std::max<std::size_t>(1, photos.size() / std::size_t(grid_photos)) == 0)) {
      cv::Mat r;
      cv::hconcat(cells, r);
      grid_rows.push_back(r);
    }
  }

  nlohmann::json summary;
  const std::string md = summary_table(variants, paper_col, photos, plan, summary);
  std::cout << md;
  if (!out.empty()) {
    fs::create_directories(fs::path(out).parent_path());
    std::ofstream(out) << md;
    std::ofstream(fs::path(out).replace_extension(".json")) << nlohmann::json{{"summary", summary}, {"photos", per_photo}}.dump(1) << "\n";
  }
  if (!grid.empty() && !grid_rows.empty()) {
    cv::Mat g;
    cv::vconcat(grid_rows, g);
    fs::create_directories(fs::path(grid).parent_path());
    cv::imwrite(grid, g, {cv::IMWRITE_JPEG_QUALITY, 80});
  }
  return 0;
}
