// Consolidation of a generated bed under its own weight (seed section 3.2, Fig. 9): the DEM runs
// until the bed is steady, tracking the total kinetic and potential energy.
//
// Steady when both hold at a check: the kinetic energy is below ke_fraction of the potential energy
// released so far, and the potential energy changed by less than flat_fraction of that release over
// the last flat_window_s. A run that is not steady by max_time_s stops there, marked not steady.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"

namespace fedem_terramechanics {
namespace core {

struct ConsolidationConfig {
  double max_time_s = 2.0;
  double check_interval_s = 0.005;  ///< energy sampled (and the criterion checked) this often
  double ke_fraction = 1e-4;
  double flat_window_s = 0.05;
  double flat_fraction = 1e-3;
  double min_time_s = 0.05;  ///< never steady before this (the bed has to start moving)
  /// >= 0: consolidate first with this sand-sand friction and no rolling friction (the spheres slip
  /// into a denser packing), then again with the sand's own; < 0 (default): the sand's own throughout.
  double packing_friction = -1.0;

  void validate(const std::string& path, ValidationReport& report) const;
};

struct EnergySample {
  double time_s, kinetic_j, potential_j;
};

struct ConsolidationResult {
  std::vector<EnergySample> history;
  bool steady = false;
  double time_s = 0.0;
  std::string reason;  ///< why it stopped, in words
};

/// Runs `dem` until steady or max_time_s; `progress` (may be empty) is called at every check.
ConsolidationResult consolidate(DemSystem& dem, const ConsolidationConfig& config,
                                const std::function<void(const EnergySample&)>& progress = nullptr);

}  // namespace core
}  // namespace fedem_terramechanics
