// Parameters of the contact between two materials (one row of the seed's Table 2).
#pragma once

#include <string>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

/// How the normal and tangential dashpots are sized.
enum class DampingModel {
  /// From a coefficient of restitution e (LIGGGHTS / Chrono form):
  /// beta = ln e / sqrt(ln^2 e + pi^2), gamma = -2 sqrt(5/6) beta sqrt(S m*).
  kRestitution,
  /// Mass-proportional dashpot gamma = c m*, c a rate [1/s] (the seed's Table 2 reading).
  kMassProportionalRate,
};

/// Parses "restitution" / "rate"; throws Error listing the valid names.
DampingModel dampingModelFromName(const std::string& name);
const char* dampingModelName(DampingModel model);

/// The form of the rolling resistance (core/contact/rolling_resistance.h).
enum class RollingModel {
  kConstantTorque,  ///< constant directional torque mu_r R* F_n against the relative spin
  kElasticPlastic,  ///< elastic-plastic spring-dashpot (LIGGGHTS' epsd): a rolling spring per contact
};

/// Parses "constant_torque" / "elastic_plastic"; throws Error listing the valid names.
RollingModel rollingModelFromName(const std::string& name);
const char* rollingModelName(RollingModel model);

struct ContactPairParams {
  double friction = 0.3;          ///< Coulomb sliding friction mu [-]
  double rolling_friction = 0.0;  ///< rolling friction mu_r [-]: the torque limit is mu_r R* F_n
  DampingModel damping_model = DampingModel::kRestitution;
  double restitution = 0.5;                    ///< e in (0, 1], used by kRestitution
  double normal_damping_rate_per_s = 0.0;      ///< c_n [1/s], used by kMassProportionalRate
  double tangential_damping_rate_per_s = 0.0;  ///< c_t [1/s], used by kMassProportionalRate
  RollingModel rolling_model = RollingModel::kConstantTorque;
  double rolling_damping_ratio = 0.3;  ///< eta_r of the elastic-plastic model's dashpot [-]

  void validate(const std::string& path, ValidationReport& report) const;
};

}  // namespace core
}  // namespace fedem_terramechanics
