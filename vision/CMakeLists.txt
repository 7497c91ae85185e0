# Photo → sketch: image files, face landmarks, alignment, parsing masks and the classical synthesizer.
# The networks (libtorch) are the separate library in synthesis/.
add_library(aisketch_vision STATIC
  image_file.cpp
  safetensors_reader.cpp)
target_link_libraries(aisketch_vision
  PUBLIC aisketch_core opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json dlib::dlib)
aisketch_warnings(aisketch_vision)
