# Files in and out, checked: image files decoded to 8-bit pixels, JSON configuration read field by field
# (ConfigError naming the bad field), SVG paths read (io/svg_reader, on io/xml_shape) and plans written
# as SVG (io/svg_writer), and gnuplot figures (io/gnuplot_plot). Below every module that reads files: kinematics (robot
# profiles), planning (raster sketches), vision (photos) and the apps (training configs).
# PNG and JPEG go through libpng and libjpeg; other formats through OpenCV's imgcodecs, opened with
# dlopen only when such a file arrives (io/opencv_decoder).
add_library(aisketch_io STATIC
  image_file.cpp
  jpeg_codec.cpp
  json_fields.cpp
  opencv_decoder.cpp
  png_codec.cpp
  svg_reader.cpp
  svg_writer.cpp
  xml_shape.cpp)
target_link_libraries(aisketch_io
  PUBLIC aisketch_core opencv_core nlohmann_json::nlohmann_json
  PRIVATE opencv_imgproc PNG::PNG JPEG::JPEG Boost::headers ${CMAKE_DL_LIBS})
target_compile_definitions(aisketch_io PRIVATE AISKETCH_IMGCODECS_SONAME="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
aisketch_warnings(aisketch_io)
set_target_properties(aisketch_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
