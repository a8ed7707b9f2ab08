# The package's tests, each registered with catkin so that `catkin_make run_tests`,
# `catkin_test_results` and ctest all run and report the same set.

# fedem_add_check(NAME COMMAND ... [DEPENDENCIES targets]): a command that passes by exiting 0.
function(fedem_add_check name)
  cmake_parse_arguments(_check "" "" "COMMAND;DEPENDENCIES" ${ARGN})
  set(result ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/check-${name}.xml)
  set(cmd ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/run_check.py ${result} ${name} ${_check_COMMAND})
  string(REPLACE ";" " " cmd "${cmd}")
  catkin_run_tests_target(check ${name} check-${name}.xml COMMAND "${cmd}"
                          DEPENDENCIES ${_check_DEPENDENCIES})
endfunction()

# fedem_add_gtest(NAME SOURCES ... LIBRARY lib): a gtest executable ${PROJECT_NAME}_NAME.
function(fedem_add_gtest name)
  cmake_parse_arguments(_gt "" "LIBRARY" "SOURCES" ${ARGN})
  catkin_add_gtest(${PROJECT_NAME}_${name} ${_gt_SOURCES} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${PROJECT_NAME}_${name} PRIVATE FEDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${PROJECT_NAME}_${name} ${_gt_LIBRARY} gtest_main)
endfunction()

fedem_add_gtest(test_core LIBRARY ${CORE} SOURCES ${FEDEM_TEST_CORE_SOURCES})
fedem_add_gtest(test_io LIBRARY ${IO} SOURCES ${FEDEM_TEST_IO_SOURCES})
fedem_add_gtest(test_vehicle LIBRARY ${VEHICLE} SOURCES test/vehicle/test_rover.cc)
fedem_add_gtest(test_ros_layer LIBRARY ${ROSLAYER} SOURCES test/ros/test_conversions.cc test/ros/test_body_conversions.cc
  test/ros/test_node_config.cc)

set(T ${PROJECT_NAME})
fedem_add_check(core_has_no_ros_headers DEPENDENCIES ${CORE}
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_core_no_ros.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:${CORE}>)
fedem_add_check(angle_of_repose_end_to_end DEPENDENCIES ${T}_angle_of_repose
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_angle_of_repose.sh $<TARGET_FILE:${T}_angle_of_repose>)
fedem_add_check(stability_map_end_to_end DEPENDENCIES ${T}_stability_map
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_stability_map.sh $<TARGET_FILE:${T}_stability_map>)
fedem_add_check(wong_reece_table_end_to_end DEPENDENCIES ${T}_wong_reece_table
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_wong_reece_table.sh $<TARGET_FILE:${T}_wong_reece_table>)
fedem_add_check(make_bed_end_to_end DEPENDENCIES ${T}_make_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_make_bed.sh $<TARGET_FILE:${T}_make_bed>)
# The readers of outside data under libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, for
# FEDEM_FUZZ_SECONDS each (scripts/fuzz.sh runs them for longer).
set(FEDEM_FUZZ_SECONDS 10 CACHE STRING "seconds of fuzzing per reader in ctest fuzz_readers")
fedem_add_check(fuzz_readers DEPENDENCIES ${T}_make_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_fuzz.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/fuzz
          ${FEDEM_FUZZ_SECONDS} $<TARGET_FILE:${T}_make_bed>)
# Each build of the engine (x86-64 level) the CPU runs: chosen as asked, its kernels' tests, and its
# results against the scalar build's.
fedem_add_check(engine_levels DEPENDENCIES ${T}_dem_benchmark ${T}_test_core
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_engine_levels.sh
          $<TARGET_FILE:${T}_dem_benchmark> $<TARGET_FILE:${T}_test_core> ${CMAKE_CURRENT_BINARY_DIR}/engine_levels)
# Every executable's exit codes: 0 done, 1 bad input (2 is a diverged run, tested with the node).
fedem_add_check(tool_exit_codes DEPENDENCIES ${FEDEM_EXECUTABLES}
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_tool_exit_codes.sh ${CATKIN_DEVEL_PREFIX}/lib/${PROJECT_NAME})
fedem_add_check(rover_coupling_end_to_end DEPENDENCIES ${T}_rover_coupling
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_rover_coupling.sh $<TARGET_FILE:${T}_rover_coupling>
          ${PROJECT_SOURCE_DIR})
fedem_add_check(rover_drive_end_to_end DEPENDENCIES ${T}_rover_drive
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_rover_drive.sh $<TARGET_FILE:${T}_rover_drive> ${PROJECT_SOURCE_DIR})
# docs/configuration.md is what config_reference prints from the scene's schema.
fedem_add_check(configuration_reference_up_to_date DEPENDENCIES ${T}_config_reference
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_config_reference.sh $<TARGET_FILE:${T}_config_reference>
          ${PROJECT_SOURCE_DIR}/docs/configuration.md)
# The controllers' lock-step answer rule, without ROS.
fedem_add_check(lock_step_gate_unit
  COMMAND ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/scripts/test_lock_step_gate.py)
# What a killed pass's journal keeps and a resumed pass goes on from, without ROS.
fedem_add_check(pass_journal_unit
  COMMAND ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/scripts/test_pass_journal.py)

find_package(rostest REQUIRED)
set(SIM ${T}_sim_node)
add_rostest(test/ros/hard_terrain.test DEPENDENCIES ${SIM})
add_rostest(test/ros/lock_step.test DEPENDENCIES ${SIM})
add_rostest(test/ros/bad_input.test DEPENDENCIES ${SIM})
add_rostest(test/ros/record_bag.test DEPENDENCIES ${SIM})
add_rostest(test/ros/two_namespaces.test DEPENDENCIES ${SIM})
add_rostest(test/ros/relaunch.test DEPENDENCIES ${SIM})
add_rostest(test/ros/cosim.test DEPENDENCIES ${SIM} ${T}_terrain_node)
add_rostest(test/ros/rover.test DEPENDENCIES ${T}_rover_node)
add_rostest(test/ros/rover_drive.test DEPENDENCIES ${T}_rover_node)
add_rostest(test/ros/rover_cosim.test DEPENDENCIES ${T}_rover_node ${T}_terrain_node)
add_rostest(test/ros/bed_maker.test DEPENDENCIES ${T}_bed_maker)
# The sand-pass rostest's bed: made (or found up to date) by make_bed when the tests are built.
set(PASS_BED ${CMAKE_CURRENT_BINARY_DIR}/test_beds/pass_bin.fedembed)
add_custom_target(${T}_test_pass_bed
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/test_beds
  COMMAND $<TARGET_FILE:${T}_make_bed> --config ${PROJECT_SOURCE_DIR}/test/fixtures/config/pass_bin.yaml
          --out ${PASS_BED}
  DEPENDS ${T}_make_bed VERBATIM)
add_dependencies(tests ${T}_test_pass_bed)
add_rostest(test/ros/sand_pass.test ARGS bed:=${PASS_BED} DEPENDENCIES ${SIM} ${T}_test_pass_bed)
fedem_add_check(speed_accuracy_end_to_end DEPENDENCIES ${SIM} ${T}_test_pass_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_speed_accuracy.sh ${PROJECT_SOURCE_DIR} ${PASS_BED})
fedem_add_check(kill_and_resume DEPENDENCIES ${SIM} ${T}_test_pass_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_kill_resume.sh ${PROJECT_SOURCE_DIR} ${PASS_BED})
fedem_add_check(master_restart DEPENDENCIES ${SIM}
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_master_restart.sh)
fedem_add_check(sand_trends_end_to_end DEPENDENCIES ${SIM} ${T}_make_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_sand_trends.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:${T}_make_bed>)
fedem_add_check(bevameter_end_to_end DEPENDENCIES ${T}_bevameter ${T}_test_pass_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_bevameter.sh $<TARGET_FILE:${T}_bevameter>
          ${PROJECT_SOURCE_DIR}/test/fixtures/config/pass_bin.yaml ${PASS_BED})
# The installed package (catkin_make install): its launch files, nodes and Python helpers, in an
# environment that has only the install space. Skipped (with a message) until it is installed.
fedem_add_check(install_space_launch DEPENDENCIES ${T}_test_pass_bed
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_install_space.sh ${CMAKE_INSTALL_PREFIX}
          ${PROJECT_SOURCE_DIR} ${PASS_BED})
