#include "fedem_terramechanics/core/wheel.h"

#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

void WheelGeometry::validate() const {
  auto positive = [&](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0)
      throw Error("wheel link '" + link_name + "': " + what + " = " + std::to_string(v) +
                  " must be positive");
  };
  positive(radius_m, "radius");
  positive(width_m, "width");
  positive(mass_kg, "mass");
  for (int k = 0; k < 3; ++k) positive(inertia_diagonal_kg_m2[k], "inertia");
  mesh.validate("wheel link '" + link_name + "' mesh");
}

std::vector<ContactProbe> makeWheelProbes(const WheelGeometry& wheel, int slices,
                                          double mesh_probe_radius_m) {
  std::vector<ContactProbe> probes;
  if (!wheel.from_mesh) {
    const int n = std::max(1, slices);
    for (int i = 0; i < n; ++i) {
      const double y = wheel.width_m * ((i + 0.5) / n - 0.5);
      probes.push_back({Eigen::Vector3d(0.0, y, 0.0), wheel.radius_m});
    }
    return probes;
  }
  // Rim vertices: farther than 70 % of the radius from the axle (treads and grousers included).
  for (const auto& v : wheel.mesh.vertices) {
    const Eigen::Vector3d radial(v.x(), 0.0, v.z());
    const double rho = radial.norm();
    if (rho < 0.7 * wheel.radius_m) continue;
    const double r = std::min(mesh_probe_radius_m, rho);
    probes.push_back({v - radial / rho * r, r});
  }
  return probes;
}

}  // namespace core
}  // namespace fedem_terramechanics
