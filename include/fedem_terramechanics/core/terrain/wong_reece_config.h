// Parameters of the Wong-Reece terrain (terrain.model: wong_reece): the soil and where it lies.
#pragma once

#include <string>

#include "fedem_terramechanics/core/terrain/wong_reece.h"

namespace fedem_terramechanics {
namespace core {

struct WongReeceConfig {
  std::string soil = "dry_sand";  ///< a preset (wongReeceSoilPresetNames()) or "custom"
  WongReeceSoil custom;           ///< the soil when soil = custom
  double x_start_m = 0.0;         ///< the soil begins here along x (the hard strip, if any, ends here) [m]
  double length_m = 6.0;
  double width_m = 0.48;        ///< across y, centred on y = 0 [m]
  double surface_z_m = 0.0;     ///< the undisturbed surface (the sinkage datum) [m]
  int quadrature_points = 100;  ///< Simpson points over the contact angle
  /// Beyond this sinkage / radius the model stops (the soil does not carry the load there) [-].
  double max_sinkage_fraction = 0.5;
  double damping_ratio = 1.0;  ///< of the soil's vertical reaction, against the wheel's vertical mass [-]
  double rut_cell_m = 0.01;    ///< resolution of the rut height field (the terrain's cloud) [m]

  /// The soil in force: the preset named by `soil`, or `custom`. Throws Error for an unknown name.
  WongReeceSoil resolvedSoil() const { return soil == "custom" ? custom : wongReeceSoilPreset(soil); }
  void validate(const std::string& path, ValidationReport& report) const;
};

}  // namespace core
}  // namespace fedem_terramechanics
