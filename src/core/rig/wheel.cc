#include "fedem_terramechanics/core/rig/wheel.h"

#include <Eigen/Geometry>
#include <algorithm>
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

namespace {
// A mesh wheel's rim: its vertices farther than 70 % of the radius from the axle (treads and grousers
// included).
bool onRim(const WheelGeometry& wheel, const Eigen::Vector3d& v) {
  return std::hypot(v.x(), v.z()) >= 0.7 * wheel.radius_m;
}
}  // namespace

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
  for (const auto& v : wheel.mesh.vertices) {
    if (!onRim(wheel, v)) continue;
    const Eigen::Vector3d radial(v.x(), 0.0, v.z());
    const double rho = radial.norm();
    const double r = std::min(mesh_probe_radius_m, rho);
    probes.push_back({v - radial / rho * r, r});
  }
  return probes;
}

int fewestRimVerticesOnGround(const WheelGeometry& wheel, double tolerance_m, int orientations) {
  std::vector<Eigen::Vector2d> rim;  // (x, z) of the rim vertices
  for (const auto& v : wheel.mesh.vertices)
    if (onRim(wheel, v)) rim.emplace_back(v.x(), v.z());
  if (rim.empty()) throw Error("wheel link '" + wheel.link_name + "': no rim vertices to stand on");
  int fewest = int(rim.size());
  for (int k = 0; k < orientations; ++k) {
    const double a = 2.0 * M_PI * k / orientations, c = std::cos(a), s = std::sin(a);
    double lowest = INFINITY;
    for (const auto& v : rim) lowest = std::min(lowest, s * v.x() + c * v.y());
    int n = 0;
    for (const auto& v : rim) n += s * v.x() + c * v.y() <= lowest + tolerance_m;
    fewest = std::min(fewest, n);
  }
  return fewest;
}

double meshProbeRadius(const WheelGeometry& wheel, double load_n, double e_star_pa, double overlap_fraction) {
  if (!wheel.from_mesh) throw Error("meshProbeRadius: wheel link '" + wheel.link_name + "' has no mesh");
  if (!(load_n > 0.0 && e_star_pa > 0.0 && overlap_fraction > 0.0))
    throw Error("meshProbeRadius: needs a positive load, modulus and overlap fraction");
  // Within a hundredth of a millimetre counts as level (an STL's floats, a tessellated tip).
  const int standing = fewestRimVerticesOnGround(wheel, 1e-5);
  const double f = load_n / standing;
  const double r = std::pow(std::pow(3.0 * f / (4.0 * e_star_pa), 2.0 / 3.0) / overlap_fraction, 0.75);
  return std::min(r, 0.5 * wheel.radius_m);
}

WheelHeading wheelHeading(const Eigen::Matrix3d& rotation) {
  WheelHeading h;
  h.axle = rotation.col(1).normalized();  // (a unit vector's norm is exact: +y stays +y)
  const Eigen::Vector3d ahead = h.axle.cross(Eigen::Vector3d::UnitZ());
  h.upright = ahead.norm() > 1e-3;
  h.forward = h.upright ? Eigen::Vector3d(ahead.normalized()) : Eigen::Vector3d(rotation.col(0).normalized());
  return h;
}

Eigen::Matrix3d hubFrame(const Eigen::Matrix3d& rotation) {
  const WheelHeading h = wheelHeading(rotation);
  Eigen::Matrix3d hub;
  hub.col(0) = h.forward;
  hub.col(1) = h.axle;
  hub.col(2) = h.forward.cross(h.axle);
  return hub;
}

}  // namespace core
}  // namespace fedem_terramechanics
