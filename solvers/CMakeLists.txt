add_library(aisketch_solvers STATIC
  exact_order.cpp
  greedy_order.cpp
  local_search.cpp
  move_cost.cpp
  order_bound.cpp
  point_index.cpp
  stroke_order.cpp
  tour.cpp
  trapezoid_profile.cpp
  trapezoid_timing.cpp)
target_link_libraries(aisketch_solvers PUBLIC aisketch_kinematics PRIVATE CGAL::CGAL PkgConfig::IPOPT)
aisketch_warnings(aisketch_solvers)
