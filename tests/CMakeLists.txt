include(GoogleTest)

add_library(aisketch_test_support STATIC support/synthetic_photos.cpp support/synthetic_sketches.cpp)
target_include_directories(aisketch_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aisketch_test_support PUBLIC opencv_core opencv_imgproc GTest::gtest)
aisketch_warnings(aisketch_test_support)
target_compile_definitions(aisketch_test_support PUBLIC
  AISKETCH_TEST_BINARY="$<TARGET_FILE:aisketch>"
  AISKETCH_TEST_DATA_DIR="${AISKETCH_DATA_DIR}"
  AISKETCH_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(make_fixtures make_fixtures.cpp)
target_link_libraries(make_fixtures PRIVATE aisketch_test_support opencv_imgcodecs)
aisketch_warnings(make_fixtures)

# One suite per module; each links only what it tests. LABEL is the ctest label that selects it:
#   unit     one module's functions in-process, seconds each (scripts/test --quick runs these);
#   process  the aisketch binary or the station run as processes, emulators in real time;
#   corpus   the portrait corpora of ../shared (skipped when it is absent);
#   web      the station page in a browser.
# SERIAL: the suite's tests run alone, never beside another test (real-time emulators and 20-client
# loads that two parallel tests on 2 cores can starve).
function(aisketch_test name)
  cmake_parse_arguments(T "SERIAL" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL MATCHES "^(unit|process|corpus|web)$")
    message(FATAL_ERROR "aisketch_test(${name}): LABEL must be unit, process, corpus or web, not '${T_LABEL}'")
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} aisketch_test_support GTest::gtest_main)
  aisketch_warnings(${name})
  set(serial FALSE)
  if(T_SERIAL)
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL ${serial} LABELS ${T_LABEL})
endfunction()

aisketch_test(core_tests LABEL unit SOURCES ink_mask_test.cpp ink_thinning_test.cpp named_enum_test.cpp LIBS aisketch_core opencv_imgproc opencv_ximgproc)
aisketch_test(io_tests LABEL unit SOURCES image_codecs_test.cpp LIBS aisketch_io opencv_imgproc opencv_imgcodecs PNG::PNG)
aisketch_test(kinematics_tests LABEL unit SOURCES kinematics_test.cpp paper_plane_test.cpp robot_profile_test.cpp robot_models_test.cpp LIBS aisketch_kinematics)
aisketch_test(planning_tests LABEL unit SOURCES raster_input_test.cpp stroke_cleanup_test.cpp stroke_extraction_test.cpp stroke_importance_test.cpp svg_reader_test.cpp svg_limits_test.cpp thinning_tracer_test.cpp trail_cover_test.cpp trail_joins_test.cpp pen_up_router_test.cpp LIBS aisketch_planning aisketch_robot aisketch_solvers aisketch_io opencv_imgproc opencv_imgcodecs opencv_ximgproc)
aisketch_test(solvers_tests LABEL unit SOURCES greedy_order_test.cpp optimal_timing_test.cpp point_table_test.cpp stroke_order_test.cpp trapezoid_timing_test.cpp LIBS aisketch_solvers_ipopt aisketch_kinematics)
aisketch_test(robot_tests LABEL unit SERIAL SOURCES uarm_gcode_test.cpp rapid_moves_test.cpp pen_up_heights_test.cpp firmware_pen_up_cost_test.cpp firmware_time_bound_test.cpp arm_motion_test.cpp gcode_dialects_test.cpp uarm_driver_test.cpp firmware_emulator_test.cpp firmware_setup_test.cpp LIBS aisketch_robot aisketch_solvers)
aisketch_test(vision_tests LABEL unit SOURCES dlib_model_cache_test.cpp safetensors_test.cpp photo_input_test.cpp face_pipeline_test.cpp sketch_agreement_test.cpp sketch_parts_test.cpp tflite_test.cpp sketch_postprocess_test.cpp face_outline_test.cpp conv_chain_test.cpp photo_brows_test.cpp photo_eyes_test.cpp mouth_line_test.cpp hair_strands_test.cpp photo_padding_test.cpp LIBS aisketch_vision aisketch_vision_eval JPEG::JPEG opencv_imgcodecs dlib::dlib)
aisketch_test(synthesis_tests LABEL unit SOURCES vgg_encoder_test.cpp synthesis_losses_test.cpp synthesis_training_test.cpp dnn_synthesis_test.cpp LIBS aisketch_synthesis torch nlohmann_json::nlohmann_json opencv_imgcodecs)
aisketch_test(app_tests LABEL process SOURCES plan_command_test.cpp hostile_input_test.cpp send_command_test.cpp calibrate_command_test.cpp command_matrix_test.cpp order_command_test.cpp draw_command_test.cpp bench_batch_test.cpp train_command_test.cpp LIBS aisketch_app opencv_imgcodecs)
add_dependencies(app_tests aisketch)
aisketch_test(corpus_tests LABEL corpus SOURCES corpus_plan_test.cpp LIBS aisketch_app opencv_imgcodecs opencv_ximgproc)
add_dependencies(corpus_tests aisketch)
# The fuzz harnesses (tests/fuzz) replayed on their seeds and committed findings, without libFuzzer.
set(AISKETCH_FUZZ_HARNESSES svg_reader image_decode gcode_parser safetensors robot_profile train_config station_bodies)
set(AISKETCH_FUZZ_REPLAY_SOURCES fuzz_regressions_test.cpp)
foreach(h IN LISTS AISKETCH_FUZZ_HARNESSES)
  list(APPEND AISKETCH_FUZZ_REPLAY_SOURCES fuzz/fuzz_${h}.cpp)
  set_source_files_properties(fuzz/fuzz_${h}.cpp PROPERTIES COMPILE_DEFINITIONS "AISKETCH_FUZZ_ENTRY=aisketch_fuzz_${h};AISKETCH_FUZZ_DATA_DIR=\"${AISKETCH_DATA_DIR}\"")
endforeach()
aisketch_test(fuzz_replay_tests LABEL unit SOURCES ${AISKETCH_FUZZ_REPLAY_SOURCES} LIBS aisketch_app)
aisketch_test(station_protocol_tests LABEL unit SOURCES terminal_protocol_test.cpp request_bodies_test.cpp LIBS aisketch_app)
aisketch_test(pipeline_tests LABEL unit SOURCES time_budget_test.cpp pen_catalog_test.cpp held_out_split_test.cpp plan_settings_test.cpp LIBS aisketch_app)
aisketch_test(station_tests LABEL process SERIAL SOURCES job_store_test.cpp station_api_test.cpp station_process_test.cpp LIBS aisketch_app opencv_imgcodecs)
add_dependencies(station_tests aisketch)

# The station page end to end in headless Chromium (Playwright from tests/web; skipped, exit 77, when
# Chromium or playwright-core is missing).
find_program(AISKETCH_NODE node)
if(AISKETCH_NODE)
  add_test(NAME web.station_e2e COMMAND ${AISKETCH_NODE} ${PROJECT_SOURCE_DIR}/tests/web/station_e2e.mjs)
  set_tests_properties(web.station_e2e PROPERTIES LABELS web SKIP_RETURN_CODE 77 TIMEOUT 400
    ENVIRONMENT "AISKETCH_BIN=$<TARGET_FILE:aisketch>;AISKETCH_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")
endif()

# The installed binary and the Debian package run from any folder (cmake --install, cpack -G DEB).
add_test(NAME install.prefix COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh install ${CMAKE_BINARY_DIR})
add_test(NAME install.deb COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh deb ${CMAKE_BINARY_DIR})
set_tests_properties(install.prefix install.deb PROPERTIES LABELS process SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)

# The layer order of the source tree (cmake/check_layers.cmake), and the check failing on a planted
# violation (a planning file that includes vision/).
add_test(NAME layers.include_order COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set(AISKETCH_PLANTED_LAYERS ${CMAKE_BINARY_DIR}/test-artifacts/planted-layers)
file(MAKE_DIRECTORY ${AISKETCH_PLANTED_LAYERS}/planning)
file(WRITE ${AISKETCH_PLANTED_LAYERS}/planning/peer.cpp "#include \"vision/portrait_pipeline.hpp\"\n")
add_test(NAME layers.planted_violation_fails COMMAND ${CMAKE_COMMAND} -DROOT=${AISKETCH_PLANTED_LAYERS} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers.include_order layers.planted_violation_fails PROPERTIES LABELS unit)
# CMake wraps the message's lines: any run of blanks may be a line break.
set(AISKETCH_PLANTED_MESSAGE "planning/peer.cpp: #include .vision/portrait_pipeline.hpp. — planning/ may include only: core io kinematics solvers planning")
string(REPLACE " " "[ \n]+" AISKETCH_PLANTED_MESSAGE "${AISKETCH_PLANTED_MESSAGE}")
set_tests_properties(layers.planted_violation_fails PROPERTIES PASS_REGULAR_EXPRESSION "${AISKETCH_PLANTED_MESSAGE}")
# robot/'s rooms are ordered too: a G-code writer that includes the driver fails.
set(AISKETCH_PLANTED_ROOMS ${CMAKE_BINARY_DIR}/test-artifacts/planted-robot-rooms)
file(MAKE_DIRECTORY ${AISKETCH_PLANTED_ROOMS}/robot/gcode)
file(WRITE ${AISKETCH_PLANTED_ROOMS}/robot/gcode/writer.cpp "#include \"robot/driver/uarm_driver.hpp\"\n")
add_test(NAME layers.planted_robot_room_fails COMMAND ${CMAKE_COMMAND} -DROOT=${AISKETCH_PLANTED_ROOMS} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set(AISKETCH_PLANTED_ROOM_MESSAGE "robot/gcode/writer.cpp: #include .robot/driver/uarm_driver.hpp. — robot/gcode/ may include only: core io kinematics solvers robot/firmware robot/gcode")
string(REPLACE " " "[ \n]+" AISKETCH_PLANTED_ROOM_MESSAGE "${AISKETCH_PLANTED_ROOM_MESSAGE}")
set_tests_properties(layers.planted_robot_room_fails PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${AISKETCH_PLANTED_ROOM_MESSAGE}")

# The docs check (scripts/check-docs): every figure in README.md and docs/ is in the results file it
# cites, and every results file named is one a script writes; and the check failing on a planted
# drift (a README figure its results file does not hold).
find_program(AISKETCH_PYTHON3 python3)
if(AISKETCH_PYTHON3)
  add_test(NAME docs.figures COMMAND ${AISKETCH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-docs ${PROJECT_SOURCE_DIR})
  set(AISKETCH_PLANTED_DOCS ${CMAKE_BINARY_DIR}/test-artifacts/planted-docs)
  file(MAKE_DIRECTORY ${AISKETCH_PLANTED_DOCS}/docs ${AISKETCH_PLANTED_DOCS}/scripts ${AISKETCH_PLANTED_DOCS}/benchmarks/results)
  file(WRITE ${AISKETCH_PLANTED_DOCS}/scripts/bench "build/benchmarks/bench_plan --out \"$out/plan.md\"\n")
  file(WRITE ${AISKETCH_PLANTED_DOCS}/benchmarks/results/plan.md "| ours | 38.43 s |\n")
  file(WRITE ${AISKETCH_PLANTED_DOCS}/README.md "# Planted\n\n## Headline figures\n\nOurs takes 38.4 s, greedy 48.7 s ([plan.md](benchmarks/results/plan.md)).\n")
  add_test(NAME docs.planted_drift_fails COMMAND ${AISKETCH_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-docs ${AISKETCH_PLANTED_DOCS})
  set_tests_properties(docs.planted_drift_fails PROPERTIES PASS_REGULAR_EXPRESSION "README.md:5: 48.7 is not in plan.md")
  set_tests_properties(docs.figures docs.planted_drift_fails PROPERTIES LABELS docs)
endif()

# House style: every C++ file of the product, the tests and the benchmarks as .clang-format has it
# (skipped, exit 77, without clang-format).
add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(style.clang_format PROPERTIES LABELS docs SKIP_RETURN_CODE 77)
