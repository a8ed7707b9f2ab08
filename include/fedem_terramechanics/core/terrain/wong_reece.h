// The semi-empirical rigid-wheel model: Bekker pressure-sinkage, Janosi-Hanamoto shear and the
// Wong-Reece stress distribution (Wong, Theory of Ground Vehicles). Pure functions of the soil, the wheel,
// the sinkage and the slip; the terrain (wong_reece_terrain.h) wraps them for the rig.
//
//   sigma_1(theta) = (k_c / b + k_phi) r^n (cos theta - cos theta_1)^n        theta_m <= theta <= theta_1
//   sigma_2(theta) = sigma_1(theta_1 - (theta - theta_2) / (theta_m - theta_2) (theta_1 - theta_m))
//   tau = (c + sigma tan phi)(1 - exp(-j / K)),  j = r [(theta_1 - theta) - (1 - s)(sin theta_1 - sin theta)]
//   W = r b int (sigma cos + tau sin),  DP = r b int (tau cos - sigma sin),  T = r^2 b int tau
// Bekker's form (not Reece's) of the pressure-sinkage law; theta from the bottom dead centre; a driven
// wheel (0 <= s < 1). theta_1 = acos(1 - z / r), theta_2 = -acos(1 - lambda z / r) (0 for lambda = 0).
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

struct WongReeceSoil {
  double n = 1.1;                    ///< sinkage exponent [-]
  double k_c = 0.99e3;               ///< cohesive modulus [N/m^(n+1)]
  double k_phi = 1528.43e3;          ///< frictional modulus [N/m^(n+2)]
  double cohesion_pa = 1040.0;       ///< c [Pa]
  double friction_angle_deg = 28.0;  ///< phi [deg]
  double shear_modulus_m = 0.025;    ///< Janosi-Hanamoto K [m]
  double c1 = 0.43;                  ///< theta_m = (c1 + c2 s) theta_1
  double c2 = 0.32;
  double rear_ratio = 0.0;  ///< lambda of the exit angle (0: theta_2 = 0, Wong-Reece; 0.9 Ishigami)

  void validate(const std::string& path, ValidationReport& report) const;
};

/// Named soil sets (sources in src/core/terrain/wong_reece.cc): dry_sand, lete_sand,
/// lunar_simulant. Throws Error listing the names for any other.
WongReeceSoil wongReeceSoilPreset(const std::string& name);
std::vector<std::string> wongReeceSoilPresetNames();

struct WongReeceForces {
  double vertical_n = 0.0;            ///< W [N]
  double drawbar_pull_n = 0.0;        ///< DP = G + R [N]
  double gross_traction_n = 0.0;      ///< G = r b int tau cos theta [N]
  double resistance_n = 0.0;          ///< R = -r b int sigma sin theta (<= 0 for theta_2 >= 0) [N]
  double torque_nm = 0.0;             ///< T = r^2 b int tau, the torque the soil resists the spin with [N m]
  double entry_angle_rad = 0.0;       ///< theta_1
  double max_stress_angle_rad = 0.0;  ///< theta_m
  double exit_angle_rad = 0.0;        ///< theta_2
};

/// Stresses integrated over the contact for sinkage z (0 <= z <= r) and slip s (0 <= s < 1);
/// `shear` false gives the static wheel (no shear: tau = 0). Throws Error outside the model's domain.
WongReeceForces wongReeceForces(const WongReeceSoil& soil, double radius_m, double width_m, double sinkage_m,
                                double slip, bool shear = true, int quadrature_points = 200);

/// The sinkage at which W(z) = load (bisection to 1e-9 r). Throws Error naming the load and the most the
/// soil carries when even z = max_fraction r does not carry it.
double wongReeceSinkage(const WongReeceSoil& soil, double radius_m, double width_m, double load_n,
                        double slip, bool shear = true, double max_fraction = 1.0,
                        int quadrature_points = 200);

/// Bekker's closed-form static sinkage z_0 = [3 W / ((3 - n)(k_c + b k_phi) sqrt(D))]^(2 / (2n + 1)).
double bekkerStaticSinkage(const WongReeceSoil& soil, double radius_m, double width_m, double load_n);

}  // namespace core
}  // namespace fedem_terramechanics
