# Finds every library the pipeline uses. A missing one stops configure and names the Debian package;
# scripts/setup installs them all.

function(aisketch_missing what debian_package)
  message(FATAL_ERROR "${what} was not found: install the Debian package '${debian_package}' "
                      "(scripts/setup installs every dependency).")
endfunction()

macro(aisketch_find_package name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    aisketch_missing("${name}" "${debian_package}")
  endif()
endmacro()

find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  aisketch_missing("pkg-config" "pkg-config")
endif()

macro(aisketch_find_pkgconfig prefix module debian_package)
  pkg_check_modules(${prefix} QUIET IMPORTED_TARGET ${module})
  if(NOT ${prefix}_FOUND)
    aisketch_missing("${module} (pkg-config)" "${debian_package}")
  endif()
endmacro()

aisketch_find_package(OpenCV "libopencv-dev and libopencv-contrib-dev" 4 COMPONENTS core imgproc imgcodecs ximgproc)
# PNG and JPEG are read and written with libpng and libjpeg directly (io/png_codec, io/jpeg_codec), so
# the aisketch binary never loads OpenCV's imgcodecs and the hundred libraries behind it.
# oneDNN runs the AdaIN network's convolutions (vision/dnn/conv_chain). Found by its header and library:
# its CMake package also asks for OpenCL's development files, which the CPU side does not use.
find_path(DNNL_INCLUDE_DIR dnnl.hpp)
find_library(DNNL_LIBRARY NAMES dnnl)
if(NOT DNNL_INCLUDE_DIR OR NOT DNNL_LIBRARY)
  aisketch_missing("oneDNN" "libdnnl-dev")
endif()
add_library(aisketch_dnnl INTERFACE)
target_include_directories(aisketch_dnnl SYSTEM INTERFACE "${DNNL_INCLUDE_DIR}")
target_link_libraries(aisketch_dnnl INTERFACE "${DNNL_LIBRARY}")
aisketch_find_package(PNG "libpng-dev")
aisketch_find_package(JPEG "libjpeg-dev")
aisketch_find_package(Eigen3 "libeigen3-dev" 3.4 NO_MODULE)
aisketch_find_package(Boost "libboost-dev" 1.74)
aisketch_find_package(CGAL "libcgal-dev")
aisketch_find_package(ompl "libompl-dev")
aisketch_find_package(fcl "libfcl-dev")
aisketch_find_package(dlib "libdlib-dev")
aisketch_find_package(nlohmann_json "nlohmann-json3-dev" 3)
aisketch_find_package(CLI11 "libcli11-dev")
aisketch_find_package(Threads "libc6-dev")
aisketch_find_package(MPI "libopenmpi-dev and openmpi-bin" COMPONENTS CXX)
aisketch_find_pkgconfig(IPOPT ipopt "coinor-libipopt-dev")
aisketch_find_pkgconfig(HTTPLIB cpp-httplib "libcpp-httplib-dev")
aisketch_find_package(SQLite3 "libsqlite3-dev")

find_package(Torch QUIET)
if(NOT Torch_FOUND)
  aisketch_missing("libtorch (Torch)" "libtorch-dev")
endif()

if(AISKETCH_BUILD_TESTS)
  aisketch_find_package(GTest "libgtest-dev and libgmock-dev")
endif()
if(AISKETCH_BUILD_BENCHMARKS)
  aisketch_find_package(benchmark "libbenchmark-dev")
endif()

set(AISKETCH_DLIB_LANDMARKS "/usr/share/dlib/shape_predictor_68_face_landmarks.dat")
if(NOT EXISTS "${AISKETCH_DLIB_LANDMARKS}")
  aisketch_missing("dlib's 68-landmark model (${AISKETCH_DLIB_LANDMARKS})" "libdlib-data")
endif()

# OMPL's config names Boost libraries by absolute path; say which package brings a missing one.
foreach(lib IN LISTS OMPL_LIBRARIES)
  if(IS_ABSOLUTE "${lib}" AND NOT EXISTS "${lib}")
    string(REGEX REPLACE ".*/libboost_([a-z_]+)\\.so.*" "libboost-\\1-dev" pkg "${lib}")
    aisketch_missing("${lib} (needed by OMPL)" "${pkg}")
  endif()
endforeach()

# OMPL's config exports plain variables; wrap them in a target so it links like the rest.
if(NOT TARGET aisketch::ompl)
  add_library(aisketch::ompl INTERFACE IMPORTED)
  set_target_properties(aisketch::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of the committed encoder
