// Where the synthesis weights are: the project's own trained decoder and brow network and the
// pretrained VGG encoder (MIT, committed with its licence), all under data/models/.
#pragma once

#include <string>

namespace aisketch {

struct SynthesisWeights {
  std::string encoder, model, brows;  // empty when not found
  std::string missing;                // what is missing, in words, when adain cannot run
  bool adain_ready() const { return !encoder.empty() && !model.empty(); }
};

// Explicit paths win (and must exist); else $AISKETCH_ENCODER, data/models/cd-vgg19-16x/,
// ~/.cache/aisketch/models/cd-vgg19-16x/, then the shared folder's models/cd-vgg19-16x/ for the encoder,
// and data/models/ for the rest. An encoder found by name on those paths must have the committed
// file's SHA-256 (InputError otherwise).
SynthesisWeights find_synthesis_weights(const std::string& encoder = {}, const std::string& model = {},
                                        const std::string& brows = {});

// The person segmentation network, data/models/mediapipe-selfie-segmentation/selfie_segmentation.tflite
// under data_dir() (Apache-2.0, committed with its licence).
std::string person_segmentation_model_path();

// Lower-case hex SHA-256 of a file's bytes.
std::string file_sha256(const std::string& path);

// Prints a message on stderr the first time it is given, never again in this process.
void warn_once(const std::string& message);

}  // namespace aisketch
