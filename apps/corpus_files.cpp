#include "apps/corpus_files.hpp"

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
      const bool sketch = name.find("_final") != std::string::npos || (sub == "three_styles" && name.find('_') != std::string::npos);
      if (sketch) out.push_back(e.path());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace aisketch
