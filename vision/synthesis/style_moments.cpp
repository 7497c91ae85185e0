#include "vision/synthesis/style_moments.hpp"

#include "core/input_error.hpp"
#include "vision/synthesis/torch_tensors.hpp"
#include "vision/synthesis/training_set.hpp"

namespace aisketch {

Moments style_moments(const VggNetwork& f, const std::vector<std::filesystem::path>& sketches,
                      const std::string& style_name) {
  if (sketches.empty()) throw InputError("style '" + style_name + "' has no sketches");
  torch::NoGradGuard no_grad;
  torch::Tensor mean, sd;
  for (const auto& p : sketches) {
    const Moments m = channel_moments(f.relu4_1(torch_io::image_tensor(load_style_sketch(p))));
    mean = mean.defined() ? mean + m.mean : m.mean;
    sd = sd.defined() ? sd + m.stddev : m.stddev;
  }
  return {mean / double(sketches.size()), sd / double(sketches.size())};
}

}  // namespace aisketch
