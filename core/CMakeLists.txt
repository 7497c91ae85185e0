# The plain types every stage shares; header-only.
add_library(aisketch_core INTERFACE)
target_include_directories(aisketch_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(aisketch_core INTERFACE Eigen3::Eigen opencv_core)
