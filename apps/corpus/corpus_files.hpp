// The corpora under ../shared that benchmarks and tests walk: the AiSketcher paper's sketches and the photos.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aisketch {

// Every sketch of corpus/aisketcher (with_preprocessing and without_preprocessing *_final.jpg,
// three_styles tN_k.jpg), sorted; empty when the folder is absent.
std::vector<std::filesystem::path> aisketcher_sketches(const std::string& shared_dir);

// The photos of one corpus, sorted: "aisketcher" (aN, dN, tN), "apdrawing" (39 aligned photos) or
// "cufs" (AR and CUHK student photos); empty when the folder is absent.
std::vector<std::filesystem::path> corpus_photos(const std::string& shared_dir, const std::string& corpus);

}  // namespace aisketch
