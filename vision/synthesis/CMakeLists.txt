# The synthesis networks; libtorch stays inside this library so the rest of the tree builds and starts fast.
add_library(aisketch_synthesis STATIC vgg_encoder.cpp)
target_link_libraries(aisketch_synthesis
  PUBLIC aisketch_vision opencv_core
  PRIVATE torch opencv_imgproc nlohmann_json::nlohmann_json Eigen3::Eigen)
aisketch_warnings(aisketch_synthesis)
