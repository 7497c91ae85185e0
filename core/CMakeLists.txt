# The plain types every stage shares, and the one ink convention (core/ink_mask.hpp).
add_library(aisketch_core STATIC ink_mask.cpp ink_thinning.cpp)
target_include_directories(aisketch_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aisketch_core PUBLIC Eigen3::Eigen opencv_core PRIVATE opencv_imgproc)
aisketch_warnings(aisketch_core)
set_target_properties(aisketch_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
