# libFuzzer harnesses under AddressSanitizer and UndefinedBehaviorSanitizer: a project of its own,
# built with Debian's clang by scripts/fuzz (never by the main build, which uses GCC). Each harness
# compiles only the sources it exercises, instrumented; the libraries under them (OpenCV, FCL,
# httplib) are the system's. See docs/reliability.md.
cmake_minimum_required(VERSION 3.20)
project(aisketch_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang (libFuzzer): cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fcl REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(SANITIZE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

file(GLOB KINEMATICS_SOURCES ${ROOT}/kinematics/*.cpp ${ROOT}/io/json_fields.cpp)
file(GLOB_RECURSE ROBOT_SOURCES ${ROOT}/robot/*.cpp)
# The image reader: PNG and JPEG through libpng and libjpeg, the rest through OpenCV's imgcodecs (dlopen).
set(IMAGE_SOURCES ${ROOT}/io/image_file.cpp ${ROOT}/io/png_codec.cpp ${ROOT}/io/jpeg_codec.cpp ${ROOT}/io/opencv_decoder.cpp)
set(IMAGE_LIBS opencv_core opencv_imgproc PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS})

function(aisketch_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${ROOT})
  target_compile_options(${name} PRIVATE ${SANITIZE})
  target_link_options(${name} PRIVATE ${SANITIZE})
  target_compile_definitions(${name} PRIVATE AISKETCH_FUZZ_DATA_DIR="${ROOT}/data" AISKETCH_IMGCODECS_SONAME="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
  target_link_libraries(${name} PRIVATE Eigen3::Eigen ${F_LIBS})
endfunction()

aisketch_fuzzer(fuzz_svg_reader SOURCES ${ROOT}/io/svg_reader.cpp ${ROOT}/io/xml_shape.cpp LIBS Boost::headers opencv_core)
aisketch_fuzzer(fuzz_image_decode SOURCES ${IMAGE_SOURCES} LIBS ${IMAGE_LIBS})
aisketch_fuzzer(fuzz_gcode_parser SOURCES ${ROBOT_SOURCES} ${KINEMATICS_SOURCES} LIBS nlohmann_json::nlohmann_json fcl opencv_core Threads::Threads util)
aisketch_fuzzer(fuzz_safetensors SOURCES ${ROOT}/vision/safetensors_reader.cpp LIBS nlohmann_json::nlohmann_json)
aisketch_fuzzer(fuzz_robot_profile SOURCES ${KINEMATICS_SOURCES} LIBS nlohmann_json::nlohmann_json fcl opencv_core)
aisketch_fuzzer(fuzz_train_config SOURCES ${ROOT}/apps/commands/train_config.cpp ${ROOT}/apps/corpus/corpus_files.cpp ${ROOT}/io/json_fields.cpp
                LIBS nlohmann_json::nlohmann_json)
aisketch_fuzzer(fuzz_station_bodies SOURCES ${ROOT}/apps/station/request_bodies.cpp ${ROOT}/apps/station/terminal_protocol.cpp
                ${ROOT}/apps/station/job_state.cpp ${IMAGE_SOURCES}
                LIBS nlohmann_json::nlohmann_json PkgConfig::HTTPLIB ${IMAGE_LIBS} Threads::Threads)
