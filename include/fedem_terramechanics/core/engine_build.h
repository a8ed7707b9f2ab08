// Which build of the engine a process runs, and the one Eigen layout every build shares.
//
// The core library is built once per x86-64 level (CMakeLists.txt); the dynamic loader picks one when
// the program starts. FEDEM_ENGINE=x86-64 | x86-64-v3 | x86-64-v4 in the environment asks for
// another: a program that loads another copy is run again at once for that one (auto, or unset, keeps
// the loader's choice; a name that is none of them, or a level the CPU cannot run, stops the program
// with a message and exit code 1). Every build, and every program or package that uses its headers, must give
// Eigen's fixed-size types the same alignment, or an object made by one and read by another is read
// wrongly: the package's CMake configuration defines EIGEN_MAX_STATIC_ALIGN_BYTES=16 for its targets
// and for downstream catkin packages.
#pragma once

#include <Eigen/Core>

static_assert(EIGEN_MAX_STATIC_ALIGN_BYTES == 16,
              "fedem_terramechanics: compile with -DEIGEN_MAX_STATIC_ALIGN_BYTES=16 (find_package(catkin "
              "COMPONENTS fedem_terramechanics) sets it), the alignment its libraries are built with");

namespace fedem_terramechanics {
namespace core {

/// The x86-64 level the running engine was compiled for: "x86-64", "x86-64-v3" or "x86-64-v4".
const char* engineLevel();
/// The level and its vector path, for start-up lines: e.g. "x86-64-v3 (AVX2 + FMA)".
const char* enginePath();

}  // namespace core
}  // namespace fedem_terramechanics
