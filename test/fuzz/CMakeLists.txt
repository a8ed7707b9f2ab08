# The core and io sources built with clang, AddressSanitizer and UndefinedBehaviorSanitizer (apart from
# the catkin build, which is GCC's), and on them: libFuzzer harnesses for the readers of outside data
# (test/check_fuzz.sh builds and runs them for seconds each, ctest fuzz_readers; scripts/fuzz.sh for
# longer), and with -DFEDEM_SANITIZED_TESTS=ON the core and io unit tests (scripts/sanitize.sh).
# -DFEDEM_LEVEL=x86-64-v3 builds the engine for that level instead of baseline x86-64.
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

set(FEDEM_LEVEL x86-64 CACHE STRING "the x86-64 level the engine is built for")
option(FEDEM_SANITIZED_TESTS "build the core and io unit tests on the sanitized libraries" OFF)
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
set(SOURCES ${FEDEM_CORE_SOURCES} ${FEDEM_IO_SOURCES} src/ros/node_config.cc)
list(TRANSFORM SOURCES PREPEND ${ROOT}/)
# The sanitized libraries: NAME built with the optimisation OPT and the further options of ARGN.
function(fedem_sanitized_library name opt)
  add_library(${name} STATIC ${SOURCES})
  target_include_directories(${name} PUBLIC ${ROOT}/include ${urdfdom_INCLUDE_DIRS})
  target_compile_definitions(${name} PUBLIC EIGEN_MAX_STATIC_ALIGN_BYTES=16
                             PRIVATE FEDEM_ENGINE_LEVEL="${FEDEM_LEVEL}")
  target_compile_options(${name} PUBLIC -g ${opt} -march=${FEDEM_LEVEL} ${SANITIZE} ${ARGN})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp ${urdfdom_LIBRARIES}
                        console_bridge::console_bridge)
endfunction()
# The fuzzers' copy carries libFuzzer's coverage instrumentation on every branch.
fedem_sanitized_library(fedem_fuzz_readers -O1 -fsanitize=fuzzer-no-link)

foreach(reader scene urdf stl particle_text dem_state rig_state command rosparam save_path)
  add_executable(fuzz_${reader} fuzz_${reader}.cc)
  target_link_libraries(fuzz_${reader} fedem_fuzz_readers)
  target_link_options(fuzz_${reader} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
endforeach()
# The parameter server's values: ROS's XML-RPC library (not instrumented) and the ROS layer's
# conversion to YAML.
find_library(XMLRPCPP xmlrpcpp REQUIRED)
find_path(XMLRPCPP_INCLUDE xmlrpcpp/XmlRpcValue.h REQUIRED)
target_sources(fuzz_rosparam PRIVATE ${ROOT}/src/ros/xmlrpc_yaml.cc)
target_include_directories(fuzz_rosparam PRIVATE ${XMLRPCPP_INCLUDE})
target_link_libraries(fuzz_rosparam ${XMLRPCPP})

if(FEDEM_SANITIZED_TESTS)
  # The unit tests' copy has no coverage instrumentation and is optimised (-O2, assertions on): the
  # physics tests step beds for seconds, and -O1 with coverage makes them hundreds of times slower
  # than the catkin build, too slow for the whole suite to run under the sanitizers.
  fedem_sanitized_library(fedem_sanitized -O2)
  find_package(GTest REQUIRED)
  foreach(suite core io)
    string(TOUPPER ${suite} SUITE)
    set(tests ${FEDEM_TEST_${SUITE}_SOURCES})
    list(TRANSFORM tests PREPEND ${ROOT}/)
    add_executable(sanitized_test_${suite} ${tests})
    target_compile_definitions(sanitized_test_${suite} PRIVATE FEDEM_SOURCE_DIR="${ROOT}")
    target_link_libraries(sanitized_test_${suite} fedem_sanitized GTest::gtest_main)
    target_link_options(sanitized_test_${suite} PRIVATE ${SANITIZE})
  endforeach()
endif()
