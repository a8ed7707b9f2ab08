cmake_minimum_required(VERSION 3.16)
project(fedem_terramechanics CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)
# The DEM pair loop is written to vectorise (core/dem/pair_batch.h): sqrt must not set errno, and the
# contact law's selects must be free to compute both sides. Neither changes a result.
add_compile_options(-fno-math-errno -fno-trapping-math)
# The package builds for every x86-64 CPU: everything but the engine for the baseline instruction
# set, the engine (the core library) once per x86-64 level, the loader choosing at run time (below).
# One Eigen alignment for every target and every level (Eigen would align its 4-double types to the
# widest vector the compiler is told of), so that objects have one layout whatever the instruction
# set; downstream packages get the same through cmake/fedem_terramechanics-extras.cmake.in.
set(FEDEM_BASELINE_ARCH x86-64)
add_compile_options(-march=${FEDEM_BASELINE_ARCH})
add_compile_definitions(EIGEN_MAX_STATIC_ALIGN_BYTES=16)

find_package(catkin REQUIRED COMPONENTS
  roscpp roslib std_msgs std_srvs geometry_msgs sensor_msgs diagnostic_msgs diagnostic_updater
  rosgraph_msgs tf2_ros nav_msgs message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
# What downstream packages get through catkin_package(DEPENDS ...): the installed headers include
# Eigen and yaml-cpp.
set(EIGEN3_INCLUDE_DIRS ${EIGEN3_INCLUDE_DIR})
set(YAML_CPP_INCLUDE_DIRS ${YAML_CPP_INCLUDE_DIR})

catkin_python_setup()
add_message_files(FILES WheelCommand.msg WheelState.msg BodyStates.msg BodyWrenches.msg RoverCommand.msg
  RoverState.msg)
add_service_files(FILES SaveState.srv MakeBed.srv TerrainHeight.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

# Every target is named after the package, so that the package builds beside any other in one
# workspace; executables keep their short names on disk (devel/lib/<package>/ is this package's own).
set(CORE ${PROJECT_NAME}_core)
set(IO ${PROJECT_NAME}_io)
set(ROSLAYER ${PROJECT_NAME}_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${CORE} ${IO} ${PROJECT_NAME}_vehicle ${ROSLAYER}
  CATKIN_DEPENDS message_runtime roscpp std_msgs std_srvs geometry_msgs sensor_msgs diagnostic_msgs
                 diagnostic_updater rosgraph_msgs tf2_ros nav_msgs
  DEPENDS EIGEN3 YAML_CPP
  CFG_EXTRAS fedem_terramechanics-extras.cmake)

# ---- physics core: Eigen and the standard library only (test/check_core_no_ros.sh enforces it) ----
# The source lists of the libraries (shared with the fuzzing build, test/fuzz/).
include(cmake/fedem_sources.cmake)

# The engine is built at three x86-64 levels, each a whole copy of the core library with the same
# name and soname, so that its vector paths (the pair gather, the contact law, the kicks) and every
# formula around them are compiled for one instruction set:
#   x86-64     lib/                                the scalar path; runs on any x86-64 CPU
#   x86-64-v3  lib/glibc-hwcaps/x86-64-v3/         AVX2 and FMA: taken on every CPU that has them
#   x86-64-v4  lib/fedem_terramechanics_x86-64-v4/ AVX-512: taken only when asked for
# Every program links the baseline copy; glibc's dynamic loader (2.33 and later) loads instead the
# copy in the highest glibc-hwcaps folder beside it that the CPU runs. The AVX-512 copy is not in such
# a folder because the AVX2 copy is the faster one on the AVX-512 CPUs it has been measured on
# (docs/benchmark.md); docs/model.md says how to run another. core::enginePath() names the one
# a process runs.
function(fedem_core_library target level output_dir)
  add_library(${target} ${FEDEM_CORE_SOURCES})
  target_compile_options(${target} PRIVATE -march=${level})
  target_compile_definitions(${target} PRIVATE FEDEM_ENGINE_LEVEL="${level}")
  target_include_directories(${target} PUBLIC include)
  target_link_libraries(${target} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${CORE})
  if(output_dir)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                          ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_LIB_DESTINATION}/${output_dir})
  endif()
endfunction()
fedem_core_library(${CORE} ${FEDEM_BASELINE_ARCH} "")
fedem_core_library(${CORE}_v3 x86-64-v3 glibc-hwcaps/x86-64-v3)
fedem_core_library(${CORE}_v4 x86-64-v4 ${PROJECT_NAME}_x86-64-v4)
# (Built whenever the baseline copy is, so that no program loads a stale level copy.)
add_dependencies(${CORE} ${CORE}_v3 ${CORE}_v4)

# ---- loaders: URDF (urdfdom), STL, YAML -> core structs ----
add_library(${IO} ${FEDEM_IO_SOURCES})
target_include_directories(${IO} PUBLIC include)
target_link_libraries(${IO} PUBLIC ${CORE} yaml-cpp ${urdfdom_LIBRARIES} console_bridge::console_bridge)

# ---- vehicles: multibody rovers over the terrains (DART), no ROS ----
find_package(DART 6 REQUIRED COMPONENTS utils-urdf CONFIG)
set(VEHICLE ${PROJECT_NAME}_vehicle)
add_library(${VEHICLE} src/vehicle/rover_config.cc src/vehicle/rover_scene.cc src/vehicle/rover_simulation.cc src/vehicle/terrain_link.cc
  src/vehicle/skid_steer.cc)
target_include_directories(${VEHICLE} PUBLIC include)
target_link_libraries(${VEHICLE} PUBLIC ${IO} PRIVATE dart dart-utils-urdf)

# ---- ROS layer: the node, message conversions ----
add_library(${ROSLAYER}
  src/ros/conversions.cc
  src/ros/body_conversions.cc
  src/ros/node_config.cc
  src/ros/node_support.cc
  src/ros/terrain_node_config.cc
  src/ros/xmlrpc_yaml.cc
  src/ros/sim_node.cc
  src/ros/terrain_node.cc
  src/ros/rover_node_config.cc
  src/ros/rover_node.cc
  src/ros/remote_terrain_link.cc
  src/ros/bed_maker_node.cc)
target_include_directories(${ROSLAYER} PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${ROSLAYER} PUBLIC ${IO} ${VEHICLE} ${catkin_LIBRARIES})
add_dependencies(${ROSLAYER} ${PROJECT_NAME}_generate_messages_cpp)

# fedem_executable(NAME SOURCE LIBRARY): target ${PROJECT_NAME}_NAME, file NAME.
set(FEDEM_EXECUTABLES)
function(fedem_executable name source library)
  add_executable(${PROJECT_NAME}_${name} ${source})
  set_target_properties(${PROJECT_NAME}_${name} PROPERTIES OUTPUT_NAME ${name})
  target_link_libraries(${PROJECT_NAME}_${name} ${library})
  set(FEDEM_EXECUTABLES ${FEDEM_EXECUTABLES} ${PROJECT_NAME}_${name} PARENT_SCOPE)
endfunction()

fedem_executable(sim_node src/nodes/sim_node_main.cc ${ROSLAYER})
fedem_executable(terrain_node src/nodes/terrain_node_main.cc ${ROSLAYER})
fedem_executable(rover_node src/nodes/rover_node_main.cc ${ROSLAYER})
fedem_executable(bed_maker src/nodes/bed_maker_main.cc ${ROSLAYER})
# The command-line tools: CLI11 for their arguments (tools/tool_args.h).
foreach(tool dem_benchmark make_bed bed_study angle_of_repose stability_map wong_reece_table bevameter)
  fedem_executable(${tool} tools/${tool}.cc ${IO})
  target_link_libraries(${PROJECT_NAME}_${tool} CLI11::CLI11)
endforeach()
foreach(tool rover_coupling rover_drive)
  fedem_executable(${tool} tools/${tool}.cc ${VEHICLE})
  target_link_libraries(${PROJECT_NAME}_${tool} CLI11::CLI11)
endforeach()
# (The reference documents the node's settings too, which the ROS layer owns.)
fedem_executable(config_reference tools/config_reference.cc ${ROSLAYER})
target_link_libraries(${PROJECT_NAME}_config_reference CLI11::CLI11)

install(TARGETS ${CORE} ${IO} ${VEHICLE} ${ROSLAYER} ${FEDEM_EXECUTABLES}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(TARGETS ${CORE}_v3 LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}/glibc-hwcaps/x86-64-v3)
install(TARGETS ${CORE}_v4 LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}/${PROJECT_NAME}_x86-64-v4)
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS
    scripts/slip_sweep_controller.py scripts/pass_controller.py scripts/summarize_bag.py
    scripts/sand_sweep.py scripts/plot_sand_sweep.py scripts/soak.py scripts/cosim_rig_client.py
    scripts/compare_sweeps.py scripts/rover_controller.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- tests ----
if(CATKIN_ENABLE_TESTING)
  include(cmake/fedem_tests.cmake)
endif()
