#include "vision/synthesis/training_set.hpp"

#include <fstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"
#include "vision/portrait_pipeline.hpp"
#include "vision/sketch_postprocess.hpp"
#include "vision/xdog_synthesizer.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

// A PNG this cache wrote earlier; empty when it is missing or damaged (the sample is then rebuilt).
cv::Mat read_cached_png(const fs::path& path, bool color) {
  try {
    return read_image_file(path.string(), {kInputLimits.max_megapixels, color});
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

std::vector<ContentSample> prepare_content(const std::vector<fs::path>& photos, const fs::path& cache_dir,
                                           const std::function<void(std::size_t, std::size_t)>& progress, std::vector<std::string>* skipped) {
  fs::create_directories(cache_dir);
  const fs::path manifest_path = cache_dir / "manifest.json";
  nlohmann::json manifest = nlohmann::json::object();
  if (fs::exists(manifest_path)) {
    try {
      std::ifstream in(manifest_path);
      manifest = nlohmann::json::parse(in);
    } catch (const std::exception&) {
      manifest = nlohmann::json::object();  // a damaged cache is rebuilt
    }
  }
  std::unique_ptr<PortraitPipeline> pipeline;
  std::vector<ContentSample> out;
  for (std::size_t i = 0; i < photos.size(); ++i) {
    const std::string key = photos[i].string();
    const std::string stem = std::to_string(std::hash<std::string>{}(key));
    const fs::path portrait_png = cache_dir / (stem + "_portrait.png"), mask_png = cache_dir / (stem + "_mask.png");
    ContentSample s{key, {}, {}};
    if (manifest.contains(key)) {
      if (manifest[key] == "no face") {
        if (skipped) skipped->push_back(key);
        if (progress) progress(i + 1, photos.size());
        continue;
      }
      s.portrait = read_cached_png(portrait_png, true);
      s.mask = read_cached_png(mask_png, false);
    }
    if (s.portrait.empty() || s.mask.empty() || s.portrait.size() != s.mask.size()) {
      if (!pipeline) {
        PortraitOptions o;
        o.background = BackgroundMode::remove;  // the committed decoder learned from portraits on white
        pipeline = std::make_unique<PortraitPipeline>(o, std::make_unique<XdogSynthesizer>());
      }
      const PortraitResult r = pipeline->preprocess(read_photo(key));
      if (r.universal) {
        manifest[key] = "no face";
        if (skipped) skipped->push_back(key);
        if (progress) progress(i + 1, photos.size());
        continue;
      }
      s.portrait = r.portrait;
      s.mask = r.sparsity;
      write_image_file(portrait_png.string(), s.portrait);
      write_image_file(mask_png.string(), s.mask);
      manifest[key] = stem;
      std::ofstream(manifest_path) << manifest.dump(1);
    }
    out.push_back(std::move(s));
    if (progress) progress(i + 1, photos.size());
  }
  std::ofstream(manifest_path) << manifest.dump(1);
  return out;
}

cv::Mat load_style_sketch(const fs::path& path, int max_side) {
  cv::Mat gray = read_image_file(path.string(), {kInputLimits.max_megapixels, false});
  if (gray.cols < 32 || gray.rows < 32)
    throw InputError("style sketch '" + path.string() + "' is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                     " px; at least 32x32 is needed");
  const double s = double(max_side) / std::max(gray.cols, gray.rows);
  if (s < 1) cv::resize(gray, gray, {}, s, s, cv::INTER_AREA);
  cv::Mat bin = binary_picture(gray, 0.5);
  const double ink = 1.0 - cv::countNonZero(bin) / double(bin.total());
  if (ink < 0.002) throw InputError("style sketch '" + path.string() + "' is blank: it has no dark lines");
  if (ink > 0.9) throw InputError("style sketch '" + path.string() + "' is almost all ink; a style needs lines on paper");
  return bin;
}

}  // namespace aisketch
