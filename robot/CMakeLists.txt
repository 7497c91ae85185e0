add_library(aisketch_robot STATIC
  feedrate.cpp
  firmware_emulator.cpp
  firmware_feeds.cpp
  firmware_interpreter.cpp
  firmware_pen_up_cost.cpp
  firmware_time_bound.cpp
  firmware_time_estimator.cpp
  gcode_lines.cpp
  gcode_parser.cpp
  gcode_precheck.cpp
  gcode_writer.cpp
  grbl_gcode.cpp
  grbl_planner.cpp
  safety_check.cpp
  serial_port.cpp
  trajectory_json.cpp
  driver_link.cpp
  stream_session.cpp
  uarm_driver.cpp
  pen_up_heights.cpp
  rapid_moves.cpp
  uarm_gcode.cpp)
target_link_libraries(aisketch_robot PUBLIC aisketch_solvers aisketch_kinematics nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
aisketch_warnings(aisketch_robot)
