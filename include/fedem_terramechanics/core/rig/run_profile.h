// Where a run's wall time goes: by stage of the pass (start-up, hard ground, entering the soft ground,
// steady travel on it) and, within each, by part of the terrain's step, with the particle-steps that
// each stage cost. The node keeps one for its run (node.profile_file).
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace core {

class WheelSimulation;

enum class RunStage : std::uint8_t { kStartUp = 0, kHardGround = 1, kEntering = 2, kSteady = 3 };
constexpr int kRunStages = 4;
const char* runStageName(RunStage stage);

/// The stage of the rig's present state: start-up until it drives (lowering, loading, holding); then
/// hard ground until the wheel's centre is over soft ground; entering until the centre is a wheel
/// radius into it; steady travel after (the part of a pass whose means are its answer, as
/// fedem_terramechanics.sand_runs splits it).
RunStage runStageOf(const WheelSimulation& sim);

struct StageCost {
  double sim_s = 0.0;   ///< simulated time [s]
  double wall_s = 0.0;  ///< wall time of the simulation's steps [s]
  std::int64_t steps = 0;
  TerrainCost terrain;  ///< the terrain's share of wall_s, by part, and its particle-steps
};

class RunProfile {
 public:
  /// One step of `sim`, timed and counted to the stage it starts in. Lets the simulation's exceptions
  /// through (a step that throws is not counted).
  void step(WheelSimulation& sim);
  const StageCost& stage(RunStage s) const { return stages_[std::size_t(s)]; }
  StageCost total() const;
  /// A row per stage, one for the total, then the rows of `more` (the caller's own parts): stage,
  /// sim_s, steps, wall_s, particle_steps, ns_per_particle_step, the terrain's parts [s] and rest_s
  /// (the rig and the hard strip).
  void writeCsv(std::ostream& out, const std::vector<std::pair<std::string, StageCost>>& more = {}) const;

 private:
  std::array<StageCost, kRunStages> stages_{};
};

}  // namespace core
}  // namespace fedem_terramechanics
