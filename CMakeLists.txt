cmake_minimum_required(VERSION 3.16)
project(fedem_terramechanics CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
# The DEM pair loop is written to vectorise (core/pair_batch.h): sqrt must not set errno, and the
# contact law's selects must be free to compute both sides. Neither changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)
# Gathers (AVX2, AVX-512) are what lets it vectorise, so the package is built for the CPU it is
# built on (it is built from source where it runs). Every target gets the same flag: Eigen's
# alignment, and so its objects' layout, follows the instruction set.
option(FEDEM_NATIVE_ARCH "Build for this machine's CPU (-march=native)" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native FEDEM_HAS_MARCH_NATIVE)
if(FEDEM_NATIVE_ARCH AND FEDEM_HAS_MARCH_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib std_msgs std_srvs geometry_msgs sensor_msgs diagnostic_msgs rosgraph_msgs tf2_ros
  message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_library(URDFDOM_MODEL_LIB urdfdom_model REQUIRED)
find_library(CONSOLE_BRIDGE_LIB console_bridge REQUIRED)

add_message_files(FILES WheelCommand.msg WheelState.msg)
add_service_files(FILES SaveState.srv MakeBed.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES fedem_core fedem_io fedem_ros
  CATKIN_DEPENDS message_runtime roscpp std_msgs geometry_msgs sensor_msgs)

# ---- physics core: Eigen and the standard library only (test/check_core_no_ros.sh enforces it) ----
add_library(fedem_core
  src/core/error.cc
  src/core/material.cc
  src/core/triangle_mesh.cc
  src/core/mesh_surface.cc
  src/core/wheel.cc
  src/core/rigid_terrain.cc
  src/core/scene_config.cc
  src/core/terrain_factory.cc
  src/core/wheel_simulation.cc
  src/core/pair_batch.cc
  src/core/state_file.cc
  src/core/particles.cc
  src/core/neighbor_list.cc
  src/core/surface_neighbor_list.cc
  src/core/thread_partition.cc
  src/core/half_kicks.cc
  src/core/dem_system.cc
  src/core/spin_mode.cc
  src/core/dem_state_file.cc
  src/core/bed_generation.cc
  src/core/consolidation.cc
  src/core/bed_file.cc
  src/core/dem_terrain.cc
  src/core/wong_reece.cc
  src/core/wong_reece_terrain.cc
  src/core/bevameter.cc)
target_include_directories(fedem_core PUBLIC include)
target_link_libraries(fedem_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# ---- loaders: URDF (urdfdom), STL, YAML -> core structs ----
add_library(fedem_io
  src/io/yaml_reader.cc
  src/io/scene_yaml.cc
  src/io/stl_reader.cc
  src/io/urdf_wheel.cc
  src/io/particle_text.cc
  src/io/vtk_writer.cc
  src/io/vtk_series.cc
  src/io/bed_maker.cc)
target_include_directories(fedem_io PUBLIC include)
target_link_libraries(fedem_io PUBLIC fedem_core yaml-cpp ${URDFDOM_MODEL_LIB} ${CONSOLE_BRIDGE_LIB})

# ---- ROS layer: the node, message conversions ----
add_library(fedem_ros
  src/ros/conversions.cc
  src/ros/xmlrpc_yaml.cc
  src/ros/sim_node.cc
  src/ros/bed_maker_node.cc)
target_include_directories(fedem_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(fedem_ros PUBLIC fedem_io ${catkin_LIBRARIES})
add_dependencies(fedem_ros ${PROJECT_NAME}_generate_messages_cpp)

add_executable(sim_node src/nodes/sim_node_main.cc)
target_link_libraries(sim_node fedem_ros)
add_executable(bed_maker src/nodes/bed_maker_main.cc)
target_link_libraries(bed_maker fedem_ros)

add_executable(dem_benchmark tools/dem_benchmark.cc)
target_link_libraries(dem_benchmark fedem_io)
add_executable(make_bed tools/make_bed.cc)
target_link_libraries(make_bed fedem_io)
add_executable(bed_study tools/bed_study.cc)
target_link_libraries(bed_study fedem_core)
add_executable(angle_of_repose tools/angle_of_repose.cc)
target_link_libraries(angle_of_repose fedem_core)
add_executable(stability_map tools/stability_map.cc)
target_link_libraries(stability_map fedem_core)
add_executable(wong_reece_table tools/wong_reece_table.cc)
target_link_libraries(wong_reece_table fedem_core)
add_executable(bevameter tools/bevameter.cc)
target_link_libraries(bevameter fedem_io)

install(TARGETS fedem_core fedem_io fedem_ros sim_node bed_maker dem_benchmark bed_study make_bed wong_reece_table angle_of_repose stability_map bevameter
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/slip_sweep_controller.py scripts/pass_controller.py scripts/summarize_bag.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- tests ----
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core
    test/core/test_hertz_mindlin.cc
    test/core/test_mesh_contact.cc
    test/core/test_wheel_simulation.cc
    test/core/test_state_file.cc
    test/core/test_dem.cc
    test/core/test_dem_physics.cc
    test/core/test_dem_engine.cc
    test/core/test_bed_generation.cc
    test/core/test_consolidation.cc
    test/core/test_dem_terrain.cc
    test/core/test_wong_reece.cc
    test/core/test_pair_batch.cc
    test/core/test_rolling_resistance.cc
    test/core/test_spin_mode.cc
    test/core/test_sleep.cc
    test/core/test_bevameter.cc
    test/core/test_surface_neighbor_list.cc
    test/core/test_half_kicks.cc
    test/core/test_thread_partition.cc
    test/core/test_slab_claims.cc
    test/core/test_surface_history.cc)
  target_link_libraries(test_core fedem_core gtest_main)

  catkin_add_gtest(test_io
    test/io/test_scene_yaml.cc
    test/io/test_urdf_wheel.cc
    test/io/test_stl.cc
    test/io/test_particle_io.cc
    test/io/test_bed_maker.cc
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_io PRIVATE FEDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_io fedem_io gtest_main)

  catkin_add_gtest(test_conversions test/ros/test_conversions.cc)
  target_link_libraries(test_conversions fedem_ros gtest_main)

  add_test(NAME core_has_no_ros_headers
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_core_no_ros.sh ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE:fedem_core>)

  add_test(NAME angle_of_repose_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_angle_of_repose.sh $<TARGET_FILE:angle_of_repose>)

  add_test(NAME stability_map_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_stability_map.sh $<TARGET_FILE:stability_map>)

  add_test(NAME wong_reece_table_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_wong_reece_table.sh $<TARGET_FILE:wong_reece_table>)

  add_test(NAME make_bed_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_make_bed.sh $<TARGET_FILE:make_bed>)

  # The controllers' lock-step answer rule, without ROS.
  add_test(NAME lock_step_gate_unit
    COMMAND ${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/scripts/test_lock_step_gate.py)

  find_package(rostest REQUIRED)
  add_rostest(test/ros/hard_terrain.test DEPENDENCIES sim_node)
  add_rostest(test/ros/lock_step.test DEPENDENCIES sim_node)
  add_rostest(test/ros/bad_input.test DEPENDENCIES sim_node)
  add_rostest(test/ros/record_bag.test DEPENDENCIES sim_node)
  add_rostest(test/ros/bed_maker.test DEPENDENCIES bed_maker)
  # The sand-pass rostest's bed: made (or found up to date) by make_bed when the tests are built.
  set(PASS_BED ${CMAKE_CURRENT_BINARY_DIR}/test_beds/pass_bin.fedembed)
  add_custom_target(test_pass_bed
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/test_beds
    COMMAND $<TARGET_FILE:make_bed> --config ${PROJECT_SOURCE_DIR}/test/fixtures/config/pass_bin.yaml
            --out ${PASS_BED}
    DEPENDS make_bed VERBATIM)
  add_dependencies(tests test_pass_bed)
  add_rostest(test/ros/sand_pass.test ARGS bed:=${PASS_BED} DEPENDENCIES sim_node test_pass_bed)
  add_test(NAME speed_accuracy_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_speed_accuracy.sh ${PROJECT_SOURCE_DIR} ${PASS_BED})
  add_test(NAME sand_trends_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_sand_trends.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:make_bed>)
  add_test(NAME bevameter_end_to_end
    COMMAND bash ${PROJECT_SOURCE_DIR}/test/check_bevameter.sh $<TARGET_FILE:bevameter>
            ${PROJECT_SOURCE_DIR}/test/fixtures/config/pass_bin.yaml ${PASS_BED})
endif()
