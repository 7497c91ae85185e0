# The synthesis networks and their trainers; libtorch stays inside this library so the rest of the
# tree builds and starts fast. The aisketch binary does not link it: it loads libaisketch_torch.so,
# this library behind the small table of synthesis_plugin.hpp, when a command first needs a network
# (libtorch's start alone is about 0.7 s on 2 cores).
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
  PRIVATE torch opencv_imgproc nlohmann_json::nlohmann_json Eigen3::Eigen)
aisketch_warnings(aisketch_synthesis)

# Position-independent, since the plugin module below links it (and what it links: vision, core).
set_target_properties(aisketch_synthesis PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(aisketch_torch MODULE synthesis_plugin.cpp)
target_link_libraries(aisketch_torch PRIVATE aisketch_synthesis)
set_target_properties(aisketch_torch PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/apps
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
aisketch_warnings(aisketch_torch)
