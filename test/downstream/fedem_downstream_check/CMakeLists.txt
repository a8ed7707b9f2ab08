cmake_minimum_required(VERSION 3.16)
project(fedem_downstream_check CXX)
set(CMAKE_CXX_STANDARD 17)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS fedem_terramechanics roscpp)
catkin_package()
include_directories(${catkin_INCLUDE_DIRS})

# Target names that fedem_terramechanics also uses for its files: the workspace must still build.
add_executable(sim_node src/sim_node.cc)
target_link_libraries(sim_node ${catkin_LIBRARIES})
add_dependencies(sim_node ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_core test/test_core.cc)
  target_link_libraries(test_core ${catkin_LIBRARIES} gtest_main)
endif()
