// The corpora under ../shared that benchmarks and tests walk: the AiSketcher paper's own sketches.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aisketch {

// Every sketch of corpus/aisketcher (with_preprocessing and without_preprocessing *_final.jpg,
// three_styles tN_k.jpg), sorted; empty when the folder is absent.
std::vector<std::filesystem::path> aisketcher_sketches(const std::string& shared_dir);

}  // namespace aisketch
