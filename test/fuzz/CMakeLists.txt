# libFuzzer harnesses for the readers of outside data, built with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer over the core and io sources (one build, apart from the catkin one, which
# is GCC's). test/check_fuzz.sh builds and runs them for seconds each (ctest fuzz_readers);
# scripts/fuzz.sh for longer (docs/testing.md).
cmake_minimum_required(VERSION 3.16)
project(fedem_terramechanics_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
include(${ROOT}/cmake/fedem_sources.cmake)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(OpenMP REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(SOURCES ${FEDEM_CORE_SOURCES} ${FEDEM_IO_SOURCES} src/ros/node_config.cc)
list(TRANSFORM SOURCES PREPEND ${ROOT}/)
add_library(fedem_fuzz_readers STATIC ${SOURCES})
target_include_directories(fedem_fuzz_readers PUBLIC ${ROOT}/include ${urdfdom_INCLUDE_DIRS})
target_compile_definitions(fedem_fuzz_readers PUBLIC EIGEN_MAX_STATIC_ALIGN_BYTES=16
                           PRIVATE FEDEM_ENGINE_LEVEL="x86-64")
target_compile_options(fedem_fuzz_readers PUBLIC -g -O1 ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_libraries(fedem_fuzz_readers PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp
                      ${urdfdom_LIBRARIES} console_bridge::console_bridge)

foreach(reader scene urdf stl particle_text dem_state rig_state)
  add_executable(fuzz_${reader} fuzz_${reader}.cc)
  target_link_libraries(fuzz_${reader} fedem_fuzz_readers)
  target_link_options(fuzz_${reader} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
endforeach()
