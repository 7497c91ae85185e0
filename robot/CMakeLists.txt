# robot/: the arm's side of a plan, in four rooms, each including only those before it:
#   firmware/  firmware 4.10's behaviour: its constants and words, interpreter, Grbl planner model,
#              time estimator and lower bound, feed tuning, G0 paths, pen-up cost, emulator
#   gcode/     the text: writers (uArm 4.x, 3.x, Grbl), parser, the stream program, precheck
#   motion/    the motion as a trajectory: safety check, trajectory.json
#   driver/    streaming to the arm: serial port, link, stream session, driver
add_library(aisketch_robot STATIC
  firmware/arm_motion.cpp
  firmware/firmware_emulator.cpp
  firmware/firmware_feeds.cpp
  firmware/firmware_interpreter.cpp
  firmware/firmware_pen_up_cost.cpp
  firmware/firmware_setup.cpp
  firmware/firmware_time_bound.cpp
  firmware/firmware_time_estimator.cpp
  firmware/grbl_planner.cpp
  firmware/rapid_moves.cpp
  gcode/feedrate.cpp
  gcode/gcode_lines.cpp
  gcode/gcode_parser.cpp
  gcode/gcode_precheck.cpp
  gcode/gcode_program.cpp
  gcode/gcode_writer.cpp
  gcode/grbl_gcode.cpp
  gcode/pen_up_heights.cpp
  gcode/uarm_gcode.cpp
  motion/safety_check.cpp
  motion/trajectory_json.cpp
  driver/serial_port.cpp
  driver/driver_link.cpp
  driver/stream_session.cpp
  driver/uarm_driver.cpp)
target_link_libraries(aisketch_robot PUBLIC aisketch_solvers aisketch_kinematics nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
aisketch_warnings(aisketch_robot)
