# Files in, checked: image files decoded to 8-bit pixels and JSON configuration read field by field
# (ConfigError naming the bad field). Below every module that reads files: kinematics (robot
# profiles), planning (raster sketches), vision (photos) and the apps (training configs).
add_library(aisketch_io STATIC
  image_file.cpp
  json_fields.cpp)
target_link_libraries(aisketch_io
  PUBLIC aisketch_core opencv_core nlohmann_json::nlohmann_json
  PRIVATE opencv_imgproc opencv_imgcodecs)
aisketch_warnings(aisketch_io)
set_target_properties(aisketch_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
