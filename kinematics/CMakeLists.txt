add_library(aisketch_kinematics STATIC
  paper_plane.cpp
  robot_profile.cpp
  uarm_kinematics.cpp
  workcell_check.cpp
  arm_collision.cpp
  trajectory_limits.cpp)
target_link_libraries(aisketch_kinematics PUBLIC aisketch_io nlohmann_json::nlohmann_json PRIVATE fcl)
aisketch_warnings(aisketch_kinematics)
