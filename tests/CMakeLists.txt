include(GoogleTest)

add_library(aisketch_test_support STATIC support/synthetic_photos.cpp support/synthetic_sketches.cpp)
target_include_directories(aisketch_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aisketch_test_support PUBLIC opencv_core opencv_imgproc GTest::gtest)
target_compile_definitions(aisketch_test_support PUBLIC
  AISKETCH_TEST_BINARY="$<TARGET_FILE:aisketch>"
  AISKETCH_TEST_DATA_DIR="${AISKETCH_DATA_DIR}"
  AISKETCH_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(make_fixtures make_fixtures.cpp)
target_link_libraries(make_fixtures PRIVATE aisketch_test_support opencv_imgcodecs)

# One suite per module; each links only what it tests.
# SERIAL: the suite's tests run alone, never beside another test (real-time emulators and 20-client
# loads that two parallel tests on 2 cores can starve).
function(aisketch_test name)
  cmake_parse_arguments(T "SERIAL" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} aisketch_test_support GTest::gtest_main)
  aisketch_warnings(${name})
  if(T_SERIAL)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

aisketch_test(kinematics_tests SOURCES kinematics_test.cpp robot_profile_test.cpp robot_models_test.cpp LIBS aisketch_kinematics)
aisketch_test(planning_tests SOURCES raster_input_test.cpp stroke_extraction_test.cpp svg_reader_test.cpp svg_limits_test.cpp thinning_tracer_test.cpp trail_cover_test.cpp trail_joins_test.cpp pen_up_router_test.cpp LIBS aisketch_planning aisketch_robot)
aisketch_test(solvers_tests SOURCES greedy_order_test.cpp optimal_timing_test.cpp stroke_order_test.cpp trapezoid_timing_test.cpp LIBS aisketch_solvers_ipopt aisketch_kinematics)
aisketch_test(robot_tests SOURCES uarm_gcode_test.cpp gcode_dialects_test.cpp uarm_driver_test.cpp firmware_emulator_test.cpp LIBS aisketch_robot aisketch_solvers)
aisketch_test(vision_tests SOURCES dlib_model_cache_test.cpp safetensors_test.cpp photo_input_test.cpp face_pipeline_test.cpp sketch_agreement_test.cpp sketch_postprocess_test.cpp LIBS aisketch_vision JPEG::JPEG opencv_imgcodecs dlib::dlib)
aisketch_test(synthesis_tests SOURCES vgg_encoder_test.cpp synthesis_losses_test.cpp synthesis_training_test.cpp LIBS aisketch_synthesis torch nlohmann_json::nlohmann_json opencv_imgcodecs)
aisketch_test(app_tests SOURCES plan_command_test.cpp hostile_input_test.cpp send_command_test.cpp command_matrix_test.cpp order_command_test.cpp corpus_plan_test.cpp draw_command_test.cpp bench_batch_test.cpp train_command_test.cpp LIBS aisketch_app opencv_imgcodecs)
add_dependencies(app_tests aisketch)
# The fuzz harnesses (tests/fuzz) replayed on their seeds and committed findings, without libFuzzer.
set(AISKETCH_FUZZ_HARNESSES svg_reader image_decode gcode_parser safetensors robot_profile train_config station_bodies)
set(AISKETCH_FUZZ_REPLAY_SOURCES fuzz_regressions_test.cpp)
foreach(h IN LISTS AISKETCH_FUZZ_HARNESSES)
  list(APPEND AISKETCH_FUZZ_REPLAY_SOURCES fuzz/fuzz_${h}.cpp)
  set_source_files_properties(fuzz/fuzz_${h}.cpp PROPERTIES COMPILE_DEFINITIONS "AISKETCH_FUZZ_ENTRY=aisketch_fuzz_${h};AISKETCH_FUZZ_DATA_DIR=\"${AISKETCH_DATA_DIR}\"")
endforeach()
aisketch_test(fuzz_replay_tests SOURCES ${AISKETCH_FUZZ_REPLAY_SOURCES} LIBS aisketch_app)
aisketch_test(station_tests SERIAL SOURCES job_store_test.cpp station_api_test.cpp station_process_test.cpp LIBS aisketch_app opencv_imgcodecs)
add_dependencies(station_tests aisketch)

# The station page end to end in headless Chromium (Playwright from tests/web; skipped, exit 77, when
# Chromium or playwright-core is missing).
find_program(AISKETCH_NODE node)
if(AISKETCH_NODE)
  add_test(NAME web.station_e2e COMMAND ${AISKETCH_NODE} ${PROJECT_SOURCE_DIR}/tests/web/station_e2e.mjs)
  set_tests_properties(web.station_e2e PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400
    ENVIRONMENT "AISKETCH_BIN=$<TARGET_FILE:aisketch>;AISKETCH_ARTIFACTS=${CMAKE_BINARY_DIR}/test-artifacts")
endif()

# The installed binary and the Debian package run from any folder (cmake --install, cpack -G DEB).
add_test(NAME install.prefix COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh install ${CMAKE_BINARY_DIR})
add_test(NAME install.deb COMMAND ${PROJECT_SOURCE_DIR}/tests/install_test.sh deb ${CMAKE_BINARY_DIR})
set_tests_properties(install.prefix install.deb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
