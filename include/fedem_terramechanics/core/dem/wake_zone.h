// The space near a moving surface in which the sand is kept awake (sleeping, dem_config.h): every
// point within a reach of the surface's triangles, held as a grid of cells in the surface's body
// frame. A box around the surface would do the same work more coarsely: around a wheel, whose box
// is a square about a circle and turns with it, it takes in sand up to a wheel radius ahead of the rim.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "fedem_terramechanics/core/geometry/mesh_surface.h"

namespace fedem_terramechanics {
namespace core {

class WakeZone {
 public:
  WakeZone() = default;
  /// The cells of `surface`'s body frame within `reach_m` of its triangles. A cell is kept when its
  /// centre is within the reach plus half its diagonal, so that every point within the reach lies in
  /// a kept cell (and no point farther than the reach plus a diagonal does).
  WakeZone(const MeshSurface& surface, double reach_m);

  double reach() const { return reach_m_; }
  double cellSize() const { return cell_m_; }
  const MeshSurface* surface() const { return surface_; }
  /// Whether `body_point` (in the surface's body frame) lies in a kept cell.
  bool contains(const Eigen::Vector3d& body_point) const {
    const Eigen::Array3d c = (body_point - lo_).array() * inv_cell_;
    if (!((c >= 0.0).all() && (c < n_.cast<double>()).all())) return false;
    const Eigen::Array3i k = c.cast<int>();
    return kept_[(std::size_t(k.z()) * std::size_t(n_.y()) + std::size_t(k.y())) * std::size_t(n_.x()) +
                 std::size_t(k.x())] != 0;
  }

 private:
  const MeshSurface* surface_ = nullptr;
  double reach_m_ = -1.0;
  double cell_m_ = 1.0, inv_cell_ = 1.0;
  Eigen::Vector3d lo_ = Eigen::Vector3d::Zero();
  Eigen::Array3i n_ = Eigen::Array3i::Zero();
  std::vector<std::uint8_t> kept_;
};

}  // namespace core
}  // namespace fedem_terramechanics
