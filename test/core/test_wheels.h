// Wheels shared by the core tests.
#pragma once

#include "fedem_terramechanics/core/rig/wheel.h"

namespace fedem_terramechanics {
namespace core {
namespace test_support {

/// The rig's rigid wheel (urdf/single_wheel_rig.urdf): r = 0.16 m, b = 0.15 m, 10 kg.
inline WheelGeometry rigWheel() {
  WheelGeometry w;
  w.radius_m = 0.16;
  w.width_m = 0.15;
  w.mass_kg = 10.0;
  w.inertia_diagonal_kg_m2 = Eigen::Vector3d(0.083, 0.128, 0.083);
  w.mesh = makeCylinderMesh(0.16, 0.15, 96, 4);
  return w;
}

}  // namespace test_support
}  // namespace core
}  // namespace fedem_terramechanics
