// The wheel as the core sees it: a rigid body with its axle along +y of its own frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/triangle_mesh.h"

namespace fedem_terramechanics {
namespace core {

/// Wheel frame: origin at the wheel centre, axle along +y, forward rolling is positive spin about +y
/// (REP 103 with x forward and z up).
struct WheelGeometry {
  std::string link_name = "wheel";
  double radius_m = 0.16;  ///< outer radius, the free rolling radius r used for slip [m]
  double width_m = 0.15;   ///< extent along the axle [m]
  double mass_kg = 10.0;   ///< from the URDF <inertial> [kg]
  Eigen::Vector3d inertia_diagonal_kg_m2 = Eigen::Vector3d::Ones();  ///< about the centre, wheel frame
  /// Surface in the wheel frame: a generated cylinder, or the URDF's collision mesh (grousers etc.).
  TriangleMesh mesh;
  bool from_mesh = false;
  /// +1 when the URDF joint axis points along +y of the rig, -1 when along -y (joint sign for JointState).
  double joint_axis_sign = 1.0;

  /// Throws Error when a size is not positive and finite or the mesh is unusable.
  void validate() const;
};

/// A sphere rigidly attached to the wheel, used for the wheel's contact with rigid surfaces
/// (the surface is the sphere of infinite radius; the probe is the wheel's local curvature).
struct ContactProbe {
  Eigen::Vector3d centre_wheel_m;  ///< in the wheel frame [m]
  double radius_m;
};

/// Probes of a wheel: for a generated cylinder, `slices` spheres of the wheel radius on the axle
/// spread across the width (each touches a plane exactly where its slice of the rim would); for a
/// mesh wheel, one sphere of `mesh_probe_radius_m` behind every rim vertex, centred inwards along the
/// vertex's radial direction so that its surface passes through the vertex.
std::vector<ContactProbe> makeWheelProbes(const WheelGeometry& wheel, int slices, double mesh_probe_radius_m);

}  // namespace core
}  // namespace fedem_terramechanics
