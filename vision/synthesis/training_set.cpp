#include "vision/synthesis/training_set.hpp"

#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"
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

// The front-end's output for one photo, from the cache or computed once. The manifest maps
// "MODE:PATH" to "no face" or {file, photo_size, to_aligned}.
class FrontEndCache {
 public:
  FrontEndCache(fs::path dir, BackgroundMode mode) : dir_(std::move(dir)), mode_(mode) {
    fs::create_directories(dir_);
    if (fs::exists(manifest_path())) {
      try {
        std::ifstream in(manifest_path());
        manifest_ = nlohmann::json::parse(in);
      } catch (const std::exception&) {
        manifest_ = nlohmann::json::object();  // a damaged cache is rebuilt
      }
    }
    if (!manifest_.is_object()) manifest_ = nlohmann::json::object();
  }
  ~FrontEndCache() {
    try {
      save();
    } catch (...) {
    }
  }

  struct Entry {
    bool face = false;
    cv::Mat portrait, mask;
    cv::Size photo_size;
    cv::Matx23d to_aligned;
  };

  Entry get(const fs::path& photo) {
    const std::string key = background_mode_names()[std::size_t(mode_)] + ":" + photo.string();
    const std::string stem = std::to_string(std::hash<std::string>{}(key));
    const fs::path portrait_png = dir_ / (stem + "_portrait.png"), mask_png = dir_ / (stem + "_mask.png");
    Entry e;
    if (manifest_.contains(key)) {
      const nlohmann::json& m = manifest_[key];
      if (m == "no face") return e;
      if (m.is_object() && m.contains("to_aligned") && m["to_aligned"].size() == 6 && m.contains("photo_size")) {
        e.portrait = read_cached_png(portrait_png, true);
        e.mask = read_cached_png(mask_png, false);
        for (int i = 0; i < 6; ++i) e.to_aligned.val[i] = m["to_aligned"][std::size_t(i)].get<double>();
        e.photo_size = {m["photo_size"][0].get<int>(), m["photo_size"][1].get<int>()};
        e.face = !e.portrait.empty() && !e.mask.empty() && e.portrait.size() == e.mask.size();
        if (e.face) return e;
      }
    }
    if (!pipeline_) {
      PortraitOptions o;
      o.background = mode_;
      pipeline_ = std::make_unique<PortraitPipeline>(o, std::make_unique<XdogSynthesizer>());
    }
    const cv::Mat picture = read_photo(photo.string());
    const PortraitResult r = pipeline_->preprocess(picture);
    if (r.universal) {
      manifest_[key] = "no face";
      save();
      return {};
    }
    e = {true, r.portrait, r.sparsity, picture.size(), r.to_aligned};
    write_image_file(portrait_png.string(), e.portrait);
    write_image_file(mask_png.string(), e.mask);
    manifest_[key] = {{"file", stem},
                      {"photo_size", {picture.cols, picture.rows}},
                      {"to_aligned", std::vector<double>(e.to_aligned.val, e.to_aligned.val + 6)}};
    save();
    return e;
  }

 private:
  fs::path manifest_path() const { return dir_ / "manifest.json"; }
  void save() {
    const fs::path tmp = manifest_path().string() + ".tmp";
    std::ofstream(tmp) << manifest_.dump(1);
    fs::rename(tmp, manifest_path());
  }

  fs::path dir_;
  BackgroundMode mode_;
  nlohmann::json manifest_ = nlohmann::json::object();
  std::unique_ptr<PortraitPipeline> pipeline_;
};

}  // namespace

std::vector<ContentSample> prepare_content(const std::vector<fs::path>& photos, const fs::path& cache_dir,
                                           const ProgressFn& progress, std::vector<std::string>* skipped,
                                           BackgroundMode background) {
  FrontEndCache cache(cache_dir, background);
  std::vector<ContentSample> out;
  for (std::size_t i = 0; i < photos.size(); ++i) {
    const FrontEndCache::Entry e = cache.get(photos[i]);
    if (e.face)
      out.push_back({photos[i].string(), e.portrait, e.mask, {}});
    else if (skipped)
      skipped->push_back(photos[i].string());
    if (progress) progress(i + 1, photos.size());
  }
  return out;
}

cv::Mat align_sketch(const cv::Mat& gray_sketch, cv::Size photo_size, const cv::Matx23d& to_aligned,
                     cv::Size aligned_size) {
  cv::Mat framed, aligned;
  cv::resize(gray_sketch, framed, photo_size, 0, 0,
             photo_size.area() < gray_sketch.size().area() ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::warpAffine(framed, aligned, cv::Mat(to_aligned), aligned_size, cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                 cv::Scalar(255));
  return binary_picture(aligned, 0.5);
}

std::vector<ContentSample> prepare_pairs(const std::vector<std::pair<fs::path, fs::path>>& pairs,
                                         const fs::path& cache_dir, const ProgressFn& progress,
                                         std::vector<std::string>* skipped) {
  FrontEndCache cache(cache_dir, BackgroundMode::automatic);
  std::vector<ContentSample> out;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto& [photo, sketch] = pairs[i];
    const FrontEndCache::Entry e = cache.get(photo);
    if (e.face) {
      const cv::Mat gray = read_image_file(sketch.string(), {kInputLimits.max_megapixels, false});
      out.push_back(
          {photo.string(), e.portrait, e.mask, align_sketch(gray, e.photo_size, e.to_aligned, e.portrait.size())});
    } else if (skipped) {
      skipped->push_back(photo.string());
    }
    if (progress) progress(i + 1, pairs.size());
  }
  return out;
}

}  // namespace aisketch
