add_library(aisketch_planning STATIC
  fidelity.cpp
  pen_up_router.cpp
  stroke_filters.cpp
  stroke_importance.cpp
  stroke_ends.cpp
  stroke_cleanup.cpp
  double_line_merge.cpp
  gap_bridging.cpp
  polyline_frames.cpp
  ink_coverage.cpp
  ink_split.cpp
  mark_fill.cpp
  cgal_outlines.cpp
  medial_axis.cpp
  segment_voronoi_axis.cpp
  straight_skeleton_axis.cpp
  stroke_extractor.cpp
  raster_input.cpp
  stroke_renderer.cpp
  thinning_tracer.cpp
  trail_cover.cpp
  trail_joins.cpp)
target_link_libraries(aisketch_planning
  PUBLIC aisketch_kinematics opencv_core
  PRIVATE aisketch_io opencv_imgproc Boost::headers CGAL::CGAL aisketch::ompl fcl)
aisketch_warnings(aisketch_planning)
