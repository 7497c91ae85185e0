// Runs a TFLite model read by vision/segmentation/tflite_model.hpp on one float NHWC image: the
// operators in file order, each output kept until the last operator that reads it has run. The
// shapes are checked once, when the interpreter is made: every operator's output shape, worked out
// from its inputs, must be the one the file declares, so a model that would index past a tensor is
// refused before it runs.
#pragma once

#include <array>
#include <vector>

#include "vision/segmentation/tflite_kernels.hpp"
#include "vision/segmentation/tflite_model.hpp"

namespace aisketch::tflite {

class Interpreter {
 public:
  // Throws InputError naming `what` and the first operator whose shapes do not fit.
  Interpreter(Model model, const std::string& what);

  // The input's height, width and channels (batch 1).
  std::array<int, 3> input_shape() const { return shape_of(model_.input); }
  std::array<int, 3> output_shape() const { return shape_of(model_.output); }

  // input: input_shape() in NHWC order. Thread-compatible (one run at a time per interpreter).
  Blob run(const Blob& input) const;

 private:
  std::array<int, 3> shape_of(int tensor) const;
  Model model_;
  std::vector<int> last_use_;  // per tensor, the last operator that reads it
};

}  // namespace aisketch::tflite
