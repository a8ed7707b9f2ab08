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

#include "fedem_terramechanics/core/bed/consolidation_config.h"

namespace fedem_terramechanics {
namespace core {

class DemSystem;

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
