// The virtual bevameter: plate-sinkage and shear tests on a DEM bed, and the fits that turn them into
// the Bekker and Janosi-Hanamoto parameters of the Wong-Reece terrain, so that
// the semi-empirical model can be calibrated to the same sand the DEM models.
//
// - Plate sinkage: a rigid rectangular plate (width b, the smaller side) pressed into the bed at a
//   constant rate; p = F_z / (b l) against the sinkage z below the bed's surface under the plate (the
//   mean of the column tops over its footprint). Bekker: p = (k_c / b + k_phi) z^n, fitted from two
//   widths or more: one exponent n for all (pooled least squares of ln p on ln z), then k_c and k_phi
//   from the per-plate moduli k_eq = k_c / b + k_phi.
// - Shear: a shear ring set into the bed (its lid at the surface, the grains its walls or grousers cut
//   through removed), loaded by a dead weight to the normal pressure sigma (free to move vertically),
//   then sheared at a constant rate:
//   * annular (the standard bevameter's, the default): a flat annulus (radii r_i < r_o) with radial
//     grousers reaching d below it, turned about its vertical axis; tau = T_z / (2 pi (r_o^3 - r_i^3) / 3)
//     (a uniform stress over the annulus), j = theta (r_i + r_o) / 2. The sand it shears is the sand
//     under it: nothing is pushed ahead of it;
//   * square (side a, walls d deep): dragged along x; tau = F_x / a^2 against the displacement j. Its
//     leading wall also pushes the sand ahead of it, which the shear stress counts.
//   Janosi-Hanamoto: tau = tau_max (1 - exp(-j / K)) fitted by least squares with one K for all tests
//   and a tau_max per test, then Mohr-Coulomb tau_max = c + sigma tan(phi) through the tests' tau_max
//   against the normal stress each held.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"

namespace fedem_terramechanics {
namespace core {

/// Where a test stands on the bed and what it is made of.
struct BevameterSite {
  double x_m = 0.0, y_m = 0.0;  ///< the centre of the plate or ring
  double region_half_m = 0.2;   ///< sand further than this (in x and y) from the centre is frozen
  Material material{7.5e10, 0.3, 7800.0};
  ContactPairParams contact{0.4, 0.0, DampingModel::kMassProportionalRate, 0.5, 40.0, 35.0};
};

struct PlateTestConfig {
  double width_m = 0.05;  ///< b
  double length_m = 0.2;  ///< l >= b
  double speed_m_s = 0.05;
  double max_sinkage_m = 0.04;
  double max_pressure_pa = 2e5;  ///< the test also ends when the plate carries this (a load cell's range)
  double sample_s = 0.002;       ///< forces are averaged over each sample
  void validate(const std::string& path, ValidationReport& report) const;
};

struct PlatePoint {
  double sinkage_m, pressure_pa;
};
struct PlateTestResult {
  double width_m = 0.0, length_m = 0.0, surface_z_m = 0.0;
  std::vector<PlatePoint> curve;
};

enum class ShearRing { kAnnular, kSquare };
/// "annular" or "square"; throws ConfigError naming `what` otherwise.
ShearRing shearRingFromName(const std::string& name, const std::string& what);
const char* shearRingName(ShearRing ring);

struct ShearTestConfig {
  ShearRing ring = ShearRing::kAnnular;
  double side_m = 0.1;           ///< a (the square ring)
  double inner_radius_m = 0.03;  ///< r_i (the annular ring)
  double outer_radius_m = 0.07;  ///< r_o (the annular ring)
  int grousers = 8;              ///< radial blades under the annular ring
  double wall_depth_m = 0.03;    ///< d: how far the walls or grousers reach below the ring's lid
  double normal_pressure_pa = 1e4;
  double load_ramp_s = 0.05;       ///< the normal load is ramped in over this time
  double settle_s = 0.3;           ///< under load before shearing
  double shear_speed_m_s = 0.05;   ///< along x (square), or at the mean radius (annular)
  double shear_distance_m = 0.04;  ///< j at the end: along x, or the arc at the mean radius
  double sample_s = 0.002;
  void validate(const std::string& path, ValidationReport& report) const;
  /// The area the normal pressure acts on [m^2].
  double area() const;
};

struct ShearPoint {
  double displacement_m, shear_stress_pa, normal_stress_pa;
};
struct ShearTestResult {
  double normal_pressure_pa = 0.0;
  std::size_t displaced_grains = 0;  ///< removed where the ring was set in
  std::vector<ShearPoint> curve;
};

using BevameterProgress = std::function<void(const std::string& line)>;

/// Runs the plate test on `dem` (which it changes: run it on a copy of the bed).
PlateTestResult runPlateTest(DemSystem& dem, const BevameterSite& site, const PlateTestConfig& config,
                             const BevameterProgress& progress = {});
/// Runs the shear test on `dem` (which it changes).
ShearTestResult runShearTest(DemSystem& dem, const BevameterSite& site, const ShearTestConfig& config,
                             const BevameterProgress& progress = {});

struct BekkerFit {
  double n = 0.0, k_c = 0.0, k_phi = 0.0;  ///< [-], [N/m^(n+1)], [N/m^(n+2)]
  /// The unconstrained least squares' k_c when it came out negative (then k_c = 0 and k_phi is the
  /// moduli's mean: the fit with k_c >= 0); 0 otherwise.
  double k_c_unconstrained = 0.0;
  std::vector<double> k_eq;    ///< per plate, k_c / b + k_phi [N/m^(n+2)]
  double rms_log_error = 0.0;  ///< of ln p over the fitted points
  int points = 0;
};
/// Fits the curves' points with sinkage in [min_sinkage_m, inf) and positive pressure. Needs two
/// widths or more; throws Error otherwise (or when a curve has fewer than three such points).
BekkerFit fitBekker(const std::vector<PlateTestResult>& plates, double min_sinkage_m);

struct ShearFit {
  double cohesion_pa = 0.0, friction_angle_deg = 0.0, shear_modulus_m = 0.0;
  std::vector<double> peak_pa, normal_pa;  ///< per test: the fitted tau_max and the mean normal stress
  double rms_error_pa = 0.0;               ///< of tau over all points
};
/// Needs two tests or more at different pressures; throws Error otherwise.
ShearFit fitJanosiHanamoto(const std::vector<ShearTestResult>& tests);

}  // namespace core
}  // namespace fedem_terramechanics
