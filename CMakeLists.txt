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
  roscpp roslib std_msgs std_srvs geometry_msgs sensor_msgs diagnostic_msgs diagnostic_updater
  rosgraph_msgs tf2_ros message_generation)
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
add_message_files(FILES WheelCommand.msg WheelState.msg)
add_service_files(FILES SaveState.srv MakeBed.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

# Every target is named after the package, so that the package builds beside any other in one
# workspace; executables keep their short names on disk (devel/lib/<package>/ is this package's own).
set(CORE ${PROJECT_NAME}_core)
set(IO ${PROJECT_NAME}_io)
set(ROSLAYER ${PROJECT_NAME}_ros)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${CORE} ${IO} ${ROSLAYER}
  CATKIN_DEPENDS message_runtime roscpp std_msgs std_srvs geometry_msgs sensor_msgs diagnostic_msgs
                 diagnostic_updater rosgraph_msgs tf2_ros
  DEPENDS EIGEN3 YAML_CPP)

# ---- physics core: Eigen and the standard library only (test/check_core_no_ros.sh enforces it) ----
add_library(${CORE}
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
target_include_directories(${CORE} PUBLIC include)
target_link_libraries(${CORE} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# ---- loaders: URDF (urdfdom), STL, YAML -> core structs ----
add_library(${IO}
  src/io/yaml_reader.cc
  src/io/scene_yaml.cc
  src/io/config_reference.cc
  src/io/data_paths.cc
  src/io/stl_reader.cc
  src/io/urdf_wheel.cc
  src/io/particle_text.cc
  src/io/vtk_writer.cc
  src/io/vtk_series.cc
  src/io/bed_maker.cc)
target_include_directories(${IO} PUBLIC include)
target_link_libraries(${IO} PUBLIC ${CORE} yaml-cpp ${urdfdom_LIBRARIES} console_bridge::console_bridge)

# ---- ROS layer: the node, message conversions ----
add_library(${ROSLAYER}
  src/ros/conversions.cc
  src/ros/xmlrpc_yaml.cc
  src/ros/sim_node.cc
  src/ros/bed_maker_node.cc)
target_include_directories(${ROSLAYER} PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(${ROSLAYER} PUBLIC ${IO} ${catkin_LIBRARIES})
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
fedem_executable(bed_maker src/nodes/bed_maker_main.cc ${ROSLAYER})
# The command-line tools: CLI11 for their arguments (tools/tool_args.h).
foreach(tool dem_benchmark make_bed bed_study angle_of_repose stability_map wong_reece_table bevameter
        config_reference)
  fedem_executable(${tool} tools/${tool}.cc ${IO})
  target_link_libraries(${PROJECT_NAME}_${tool} CLI11::CLI11)
endforeach()

install(TARGETS ${CORE} ${IO} ${ROSLAYER} ${FEDEM_EXECUTABLES}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY launch config urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS
    scripts/slip_sweep_controller.py scripts/pass_controller.py scripts/summarize_bag.py
    scripts/sand_sweep.py scripts/plot_sand_sweep.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---- tests ----
if(CATKIN_ENABLE_TESTING)
  include(cmake/fedem_tests.cmake)
endif()
