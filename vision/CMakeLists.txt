# libtorch stays inside the synthesis sources (an object library), so the rest of the tree builds fast.
add_library(aisketch_vision_torch OBJECT synthesis/vgg_encoder.cpp)
target_include_directories(aisketch_vision_torch PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(aisketch_vision_torch PRIVATE torch opencv_core opencv_imgproc nlohmann_json::nlohmann_json Eigen3::Eigen)
set_target_properties(aisketch_vision_torch PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(aisketch_vision STATIC
  safetensors_reader.cpp
  $<TARGET_OBJECTS:aisketch_vision_torch>)
target_link_libraries(aisketch_vision
  PUBLIC aisketch_core opencv_core opencv_imgproc
  PRIVATE nlohmann_json::nlohmann_json dlib::dlib torch)
aisketch_warnings(aisketch_vision)
