// Triangulated finite-element surfaces: wheel, soil-bin walls, hard-terrain strip.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace fedem_terramechanics {
namespace core {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;      ///< [m], in the mesh's own frame
  std::vector<std::array<int, 3>> triangles;  ///< vertex indices, counter-clockwise seen from outside

  std::size_t size() const { return triangles.size(); }
  /// Throws Error naming `what` on an empty mesh, a bad index or a degenerate (zero-area) triangle.
  void validate(const std::string& what) const;
  Eigen::Vector3d boundsMin() const;
  Eigen::Vector3d boundsMax() const;
};

/// Closed cylinder wheel centred at the origin, axle along +y [m].
TriangleMesh makeCylinderMesh(double radius_m, double width_m, int segments_around, int segments_across);

/// Flat rectangle in the plane z = z0, spanning [x0, x1] x [y0, y1], normal +z, split into nx x ny cells.
TriangleMesh makeRectangleMesh(double x0, double x1, double y0, double y1, double z0, int nx, int ny);

/// Open-topped box (floor and four walls facing inwards) spanning [lo, hi].
/// `front_top_z` (when not NaN) lowers the top of the front wall (x = lo), where a track leads in.
TriangleMesh makeOpenBoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int cells_per_edge,
                             double front_top_z = NAN);

/// Annular shear ring about the z axis: a flat annulus (radii r_in < r_out) in the plane z = 0 and
/// `grousers` radial blades (from r_in to r_out) hanging `depth` below it; cells of about `cell_m`.
TriangleMesh makeAnnularRingMesh(double r_in, double r_out, double depth, int grousers, double cell_m);

/// Appends `other` to `mesh`.
void appendMesh(TriangleMesh& mesh, const TriangleMesh& other);

}  // namespace core
}  // namespace fedem_terramechanics
