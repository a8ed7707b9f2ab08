#include "fedem_terramechanics/core/dem/wake_zone.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/geometry/closest_point.h"

namespace fedem_terramechanics {
namespace core {

namespace {
// Cells per reach: a kept cell's farthest point is within the reach plus sqrt(3) / 6 of it.
constexpr double kCellsPerReach = 6.0;
// No more than about this many cells along the longest side (the zone of a large surface is coarser).
constexpr double kMaxCellsAcross = 96.0;
}  // namespace

WakeZone::WakeZone(const MeshSurface& surface, double reach_m) : surface_(&surface), reach_m_(reach_m) {
  if (!(reach_m >= 0.0 && std::isfinite(reach_m)))
    throw Error("WakeZone: the reach of surface '" + surface.name() + "' must be finite and >= 0");
  const TriangleMesh& mesh = surface.mesh();
  lo_ = mesh.boundsMin() - Eigen::Vector3d::Constant(reach_m);
  const Eigen::Vector3d hi = mesh.boundsMax() + Eigen::Vector3d::Constant(reach_m);
  const double span = (hi - lo_).maxCoeff();
  cell_m_ = std::max({reach_m / kCellsPerReach, span / kMaxCellsAcross, 1e-9});
  inv_cell_ = 1.0 / cell_m_;
  for (int k = 0; k < 3; ++k) n_[k] = std::max(1, int(std::ceil((hi[k] - lo_[k]) * inv_cell_)));
  kept_.assign(std::size_t(n_.x()) * std::size_t(n_.y()) * std::size_t(n_.z()), 0);
  const double keep = reach_m + 0.5 * std::sqrt(3.0) * cell_m_;  // centre distance that keeps a cell
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d tlo = a.cwiseMin(b).cwiseMin(c).array() - keep;
    const Eigen::Vector3d thi = a.cwiseMax(b).cwiseMax(c).array() + keep;
    Eigen::Array3i c0, c1;
    for (int k = 0; k < 3; ++k) {
      c0[k] = std::clamp(int(std::floor((tlo[k] - lo_[k]) * inv_cell_)), 0, n_[k] - 1);
      c1[k] = std::clamp(int(std::floor((thi[k] - lo_[k]) * inv_cell_)), 0, n_[k] - 1);
    }
    for (int z = c0.z(); z <= c1.z(); ++z)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int x = c0.x(); x <= c1.x(); ++x) {
          std::uint8_t& cell =
              kept_[(std::size_t(z) * std::size_t(n_.y()) + std::size_t(y)) * std::size_t(n_.x()) +
                    std::size_t(x)];
          if (cell) continue;
          const Eigen::Vector3d centre = lo_ + cell_m_ * (Eigen::Vector3d(x, y, z).array() + 0.5).matrix();
          cell = (closestPointOnTriangle(centre, a, b, c).point - centre).squaredNorm() <= keep * keep;
        }
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
