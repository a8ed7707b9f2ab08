// Elastic material of spheres and finite-element surfaces.
#pragma once

#include <string>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

struct Material {
  double youngs_modulus_pa = 7.5e10;  ///< E [Pa]
  double poisson_ratio = 0.3;         ///< nu [-], in [0, 0.5)
  double density_kg_m3 = 2400.0;      ///< rho [kg/m^3]

  double shearModulus() const { return youngs_modulus_pa / (2.0 * (1.0 + poisson_ratio)); }
  void validate(const std::string& path, ValidationReport& report) const;
};

/// 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b   [Pa]
double effectiveYoungsModulus(const Material& a, const Material& b);
/// 1/G* = 2(2 - nu_a)(1 + nu_a)/E_a + 2(2 - nu_b)(1 + nu_b)/E_b   [Pa]
double effectiveShearModulus(const Material& a, const Material& b);

}  // namespace core
}  // namespace fedem_terramechanics
