// URDF -> core::WheelGeometry: the wheel link's collision cylinder or mesh, its <inertial>, and the
// joint axis as the axle.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>

#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/rig/wheel.h"

namespace fedem_terramechanics {
namespace io {

/// Maps a package name to its directory (for package:// URIs); empty string when unknown.
using PackageResolver = std::function<std::string(const std::string& package)>;

struct UrdfWheelOptions {
  std::string wheel_link = "wheel";
  std::string wheel_joint = "wheel_joint";  ///< empty: the joint the wheel link hangs from
  int cylinder_segments_around = 96;        ///< tessellation of a cylinder collision geometry
  int cylinder_segments_across = 4;
};

/// The wheel and where it hangs: what the node needs for tf and JointState.
struct UrdfWheel {
  core::WheelGeometry geometry;
  std::string parent_link;  ///< the carriage link the wheel joint hangs from
  std::string joint_name;
  Eigen::Isometry3d joint_origin = Eigen::Isometry3d::Identity();  ///< wheel link in the parent at angle 0
  Eigen::Vector3d joint_axis = Eigen::Vector3d::UnitY();           ///< in the wheel link frame, unit
  /// The wheel frame's axes in the wheel link's (the same origin): the wheel frame has the parent's
  /// orientation at joint angle 0, so it is the link frame turned back by the joint origin's rotation.
  /// A link at orientation R in the world has its wheel frame at R * wheelFrameInLink().
  Eigen::Matrix3d wheelFrameInLink() const { return joint_origin.linear().transpose(); }
};

/// Parses the URDF text. Throws core::Error naming the link or joint and the problem: a malformed
/// document, a missing link or joint, a joint that is not continuous or revolute or whose child is not
/// the wheel link, no collision geometry, a geometry without size, an unreadable mesh, a missing or
/// non-positive <inertial>, a cylinder axis that is not the joint axis.
UrdfWheel wheelFromUrdf(const std::string& urdf_xml, const UrdfWheelOptions& options,
                        const PackageResolver& resolve_package = nullptr);

/// Resolves package://, file:// and plain paths to a file path; throws core::Error when it cannot.
std::string resolveMeshPath(const std::string& uri, const PackageResolver& resolve_package);
/// A resolver without ROS: the package directories on ROS_PACKAGE_PATH (each entry a package or a
/// folder of packages), matched by the <name> in their package.xml.
std::string packagePathFromEnvironment(const std::string& package);

}  // namespace io
}  // namespace fedem_terramechanics
