add_library(aisketch_solvers STATIC
  greedy_order.cpp
  trapezoid_profile.cpp
  trapezoid_timing.cpp)
target_link_libraries(aisketch_solvers PUBLIC aisketch_kinematics PRIVATE PkgConfig::IPOPT)
aisketch_warnings(aisketch_solvers)
