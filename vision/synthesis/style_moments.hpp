// A style as AdaIN uses it: the relu4_1 channel moments of one or more binarized sketches, averaged
// (libtorch-only header).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vision/synthesis/adain.hpp"
#include "vision/synthesis/vgg_network.hpp"

namespace aisketch {

// Throws InputError naming a sketch that is unreadable, tiny or blank.
Moments style_moments(const VggNetwork& encoder, const std::vector<std::filesystem::path>& sketches,
                      const std::string& style_name);

}  // namespace aisketch
