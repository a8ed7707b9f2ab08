// When a consolidating bed counts as steady (bed/consolidation.h runs it).
#pragma once

#include <string>

#include "fedem_terramechanics/core/error.h"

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

}  // namespace core
}  // namespace fedem_terramechanics
