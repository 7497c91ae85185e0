#include "apps/corpus/corpus_files.hpp"

#include <algorithm>

namespace aisketch {

std::vector<std::filesystem::path> aisketcher_sketches(const std::string& shared_dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  for (const std::string sub : {"with_preprocessing", "without_preprocessing", "three_styles"}) {
    const fs::path dir = fs::path(shared_dir) / "corpus/aisketcher" / sub;
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      const bool sketch =
          name.find("_final") != std::string::npos || (sub == "three_styles" && name.find('_') != std::string::npos);
      if (sketch) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::filesystem::path> corpus_photos(const std::string& shared_dir, const std::string& corpus) {
  namespace fs = std::filesystem;
  std::vector<fs::path> dirs;
  const fs::path root = fs::path(shared_dir) / "corpus";
  if (corpus == "aisketcher")
    dirs = {root / "aisketcher/with_preprocessing", root / "aisketcher/without_preprocessing",
            root / "aisketcher/three_styles"};
  else if (corpus == "apdrawing")
    dirs = {root / "apdrawing_test/photos"};
  else if (corpus == "cufs")
    dirs = {root / "cufs/AR/photos", root / "cufs/CUHK_student_train/photos", root / "cufs/CUHK_student_test/photos"};
  std::vector<fs::path> out;
  for (const fs::path& dir : dirs) {
    if (!fs::exists(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string stem = e.path().stem().string();
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
      if (stem.empty() || stem[0] == '.' || (ext != ".jpg" && ext != ".jpeg" && ext != ".png")) continue;
      if (corpus == "aisketcher" && stem.find('_') != std::string::npos) continue;  // the sketches
      out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace aisketch
