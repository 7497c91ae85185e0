# The synthesis networks and their trainers; libtorch stays inside this library so the rest of the
# tree builds and starts fast.
add_library(aisketch_synthesis STATIC
  adain.cpp
  adain_synthesizer.cpp
  adain_model_file.cpp
  adain_training.cpp
  brow_model_file.cpp
  brow_networks.cpp
  brow_patches.cpp
  brow_synthesizer.cpp
  brow_training.cpp
  memory_reuse.cpp
  sketch_decoder.cpp
  style_moments.cpp
  synthesis_losses.cpp
  torch_tensors.cpp
  training_log.cpp
  training_set.cpp
  vgg_encoder.cpp
  vgg_network.cpp)
target_link_libraries(aisketch_synthesis
  PUBLIC aisketch_vision opencv_core
  PRIVATE torch opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json Eigen3::Eigen)
aisketch_warnings(aisketch_synthesis)
