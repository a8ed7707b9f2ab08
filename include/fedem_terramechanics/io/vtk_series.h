// VTK output of a DEM run at a chosen interval: particles (with vertical displacement since the
// first frame) and every surface, one file each per frame, plus a ParaView .pvd index of the frames.
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"

namespace fedem_terramechanics {
namespace io {

class VtkSeries {
 public:
  /// Writes into `directory` (created if missing) every `interval_steps` steps.
  VtkSeries(std::string directory, int interval_steps);
  /// Writes a frame when the step count is a multiple of the interval; returns whether it did.
  bool maybeWrite(const core::DemSystem& dem);
  /// Writes a frame now.
  void write(const core::DemSystem& dem);
  int frames() const { return int(times_.size()); }

 private:
  std::string dir_;
  int interval_;
  std::vector<double> z0_;  // by particle id
  std::vector<double> times_;
};

}  // namespace io
}  // namespace fedem_terramechanics
