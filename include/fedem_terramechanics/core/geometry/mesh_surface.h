// A finite-element surface moving as a rigid body, with its own triangle grid for contact queries.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/geometry/closest_point.h"
#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

namespace fedem_terramechanics {
namespace core {

/// One contact between a sphere and a surface.
struct SurfaceHit {
  Eigen::Vector3d point;   ///< closest point on the surface, world [m]
  Eigen::Vector3d normal;  ///< unit normal from the surface towards the sphere centre
  double overlap_m = 0.0;  ///< sphere radius minus distance to the surface [m]
  int triangle = -1;
  TriangleRegion region = TriangleRegion::kFace;
};

class MeshSurface {
 public:
  /// @param mesh      triangles in the surface's body frame
  /// @param material  index into the scene's material table
  MeshSurface(std::string name, TriangleMesh mesh, int material);

  const std::string& name() const { return name_; }
  int material() const { return material_; }
  const TriangleMesh& mesh() const { return mesh_; }

  /// Rigid-body motion of the surface (world pose of its body frame and the frame origin's velocities).
  void setMotion(const Eigen::Isometry3d& pose, const Eigen::Vector3d& linear_velocity,
                 const Eigen::Vector3d& angular_velocity);
  const Eigen::Isometry3d& pose() const { return pose_; }
  const Eigen::Vector3d& angularVelocity() const { return angular_velocity_; }
  /// Velocity of the surface material point at world position p [m/s].
  Eigen::Vector3d velocityAt(const Eigen::Vector3d& p) const {
    return linear_velocity_ + angular_velocity_.cross(p - pose_.translation());
  }

  /// Appends the contacts of the sphere (centre, radius) in world coordinates. A sphere touching a
  /// shared edge or vertex, or an edge lying in the plane of a face it already touches, counts once.
  void findContacts(const Eigen::Vector3d& centre, double radius, std::vector<SurfaceHit>& out) const;
  /// Triangles whose grid cells meet the sphere (centre, reach), each once, sorted (the broad phase).
  void candidates(const Eigen::Vector3d& centre, double reach, std::vector<int>& out) const;
  /// findContacts restricted to the given triangles (a neighbour list kept between rebuilds).
  void findContactsAmong(const Eigen::Vector3d& centre, double radius, const int* triangles, int count,
                         std::vector<SurfaceHit>& out) const;
  /// The box around the surface at its present pose, world frame [m].
  Eigen::AlignedBox3d worldBounds() const;
  /// Largest distance any point of the surface can have moved since `pose` (bound) [m].
  double displacementSince(const Eigen::Isometry3d& pose) const;

 private:
  void buildGrid();
  // findContactsAmong's steps, in the body frame: the hits among the candidates appended to `out`;
  // several hits of one sphere ranked and merged in place (the number kept); a kept hit to the world.
  void appendHits(const Eigen::Vector3d& centre, double radius, const int* triangles, int count,
                  std::vector<SurfaceHit>& out) const;
  int rankAndMerge(SurfaceHit* hits, int n_hits, double radius) const;
  void toWorld(SurfaceHit& hit) const;

  std::string name_;
  TriangleMesh mesh_;
  int material_;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d inverse_pose_ = Eigen::Isometry3d::Identity();  // world -> body
  bool identity_pose_ = true;                                       // pose_ is exactly the identity
  Eigen::Vector3d linear_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();
  double vertex_reach_m_ = 0.0;  // the largest |v| of a vertex in the body frame
  // Per triangle, body frame: its plane (unit normal, normal . point on it) and its edges' in-plane
  // inward normals with their offsets: a point is over the face's interior when it is on the inner
  // side of all three.
  struct FaceTest {
    Eigen::Vector3d normal;
    double offset;
    Eigen::Vector3d edge_normal[3];
    double edge_offset[3];
    // 1 / |edge_normal[k]|^2: a sphere centre at height h over the plane and outside edge k's plane
    // by d (off - edge_normal . c = d |edge_normal|) is at least sqrt(h^2 + d^2) from the triangle.
    double edge_inv_len2[3];
  };
  std::vector<FaceTest> face_tests_;
  // Dense grid over the body-frame bounds; cell c holds the triangles whose bounds overlap it.
  Eigen::Vector3d grid_lo_;
  double cell_m_ = 1.0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<int> cell_start_;
  std::vector<int> cell_items_;
};

}  // namespace core
}  // namespace fedem_terramechanics
