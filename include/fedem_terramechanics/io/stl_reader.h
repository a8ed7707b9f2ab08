// STL (binary and ASCII) -> core::TriangleMesh with duplicate vertices merged.
#pragma once

#include <string>

#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

namespace fedem_terramechanics {
namespace io {

/// Throws core::Error naming the file on an unreadable, truncated or malformed file.
core::TriangleMesh readStl(const std::string& path);
/// Writes a binary STL (used by tools and tests).
void writeBinaryStl(const core::TriangleMesh& mesh, const std::string& path);

}  // namespace io
}  // namespace fedem_terramechanics
