// Reading a whole input file. Only a regular file is read: a device, a pipe or a folder given where
// a file belongs (`/dev/zero` as a mesh) would be read without end or not at all.
#pragma once

#include <string>

namespace fedem_terramechanics {
namespace core {

/// The bytes of the regular file at `path`; `what` names it in the Error thrown when it cannot be
/// opened, is not a regular file, or cannot be read whole ("STL file", "state file").
std::string readRegularFile(const std::string& path, const std::string& what);

/// Throws the same Error as readRegularFile when `path` exists but is not a regular file.
void requireRegularFile(const std::string& path, const std::string& what);

}  // namespace core
}  // namespace fedem_terramechanics
