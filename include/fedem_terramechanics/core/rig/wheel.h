// The wheel as the core sees it: a rigid body with its axle along +y of its own frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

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

/// A wheel's directions in the world, from its pose: the axle (+y of the wheel frame) and its heading,
/// the axle crossed with the vertical (the direction it rolls in on level ground). For a wheel whose
/// axle is +y they are +y and +x exactly. `upright` is false for an axle within about 0.06 degrees of
/// the vertical, where the heading is taken as the wheel frame's +x.
struct WheelHeading {
  Eigen::Vector3d axle, forward;
  bool upright = true;
};
WheelHeading wheelHeading(const Eigen::Matrix3d& wheel_rotation);
/// The wheel's hub frame, its axes as the columns (world frame): x its heading, y its axle, z = x cross
/// y (up for a level axle). It turns with the wheel's steer and camber, not with its spin: a wrench in
/// it reads as drawbar pull and rolling resistance (x), side force (y) and load (z).
Eigen::Matrix3d hubFrame(const Eigen::Matrix3d& wheel_rotation);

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

/// A mesh wheel's rim vertices (those makeWheelProbes puts probes behind) that stand within
/// `tolerance_m` of the lowest one on flat ground, in the orientation (of `orientations` about the axle)
/// where they are fewest: how few probes can carry the wheel.
int fewestRimVerticesOnGround(const WheelGeometry& wheel, double tolerance_m, int orientations = 720);

/// The probe radius from the mesh: the radius R at which `load_n`, shared by the fewest rim vertices on
/// the ground, presses each probe into flat ground by overlap_fraction * R (Hertz, effective modulus
/// e_star_pa: delta / R = (3 F / (4 E*))^(2/3) R^(-4/3)), at most half the wheel's radius. Throws Error
/// for a wheel without a mesh.
double meshProbeRadius(const WheelGeometry& wheel, double load_n, double e_star_pa, double overlap_fraction);

}  // namespace core
}  // namespace fedem_terramechanics
