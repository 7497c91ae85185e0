add_library(aisketch_solvers STATIC
  corner_blending.cpp
  exact_order.cpp
  greedy_order.cpp
  greedy_edge_order.cpp
  local_search.cpp
  move_cost.cpp
  optimal_timing.cpp
  order_bound.cpp
  point_index.cpp
  stroke_order.cpp
  timing_mode.cpp
  tour.cpp
  topp/joint_path.cpp
  topp/phase_constraints.cpp
  topp/reachability_solver.cpp
  trajectory_builder.cpp
  trapezoid_profile.cpp
  trapezoid_timing.cpp)
target_link_libraries(aisketch_solvers PUBLIC aisketch_kinematics PRIVATE CGAL::CGAL)
aisketch_warnings(aisketch_solvers)

# The Ipopt reference solution of the timing problem, for tests and studies only: Ipopt's sequential
# MUMPS carries a stub MPI that would shadow the real one in the aisketch binary (mpirun batch).
add_library(aisketch_solvers_ipopt STATIC topp/ipopt_reference.cpp)
target_link_libraries(aisketch_solvers_ipopt PUBLIC aisketch_solvers PRIVATE PkgConfig::IPOPT)
aisketch_warnings(aisketch_solvers_ipopt)
