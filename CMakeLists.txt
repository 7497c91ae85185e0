cmake_minimum_required(VERSION 3.25)
project(AiSketch VERSION 0.1.0 LANGUAGES CXX)

# Photo → line portrait → time-optimal uArm Swift Pro drawing. See README.md and DEVELOPERS.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AISKETCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AISKETCH_BUILD_BENCHMARKS "Build the microbenchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on every target (scripts/test-sanitizers).
option(AISKETCH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(AISKETCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(AiSketchWarnings)
include(AiSketchDependencies)

# Where the robot profiles, configs and fixtures live; tools accept --data to override.
set(AISKETCH_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(kinematics)
add_subdirectory(solvers)
add_subdirectory(vision)
add_subdirectory(vision/synthesis)
add_subdirectory(planning)
add_subdirectory(robot)
add_subdirectory(apps)

if(AISKETCH_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(AISKETCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(AiSketchPackaging)
