// The distance from a point to a triangle mesh by brute force over its triangles: the tests'
// reference for the engine's grids.
#pragma once

#include <algorithm>
#include <limits>

#include "fedem_terramechanics/core/geometry/closest_point.h"
#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

namespace fedem_terramechanics {
namespace core {
namespace test_support {

/// `p` in the mesh's own frame [m].
inline double distanceToMesh(const TriangleMesh& m, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles)
    best = std::min(
        best,
        (closestPointOnTriangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]).point - p).norm());
  return best;
}

}  // namespace test_support
}  // namespace core
}  // namespace fedem_terramechanics
