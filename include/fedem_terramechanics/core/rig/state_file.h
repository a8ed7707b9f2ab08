// The simulation's state files: the rig, its last report and the terrain's own state (every model's
// evolving state, the DEM's sand included), in the container of core/state_container.h. A run
// restored from one continues bit for bit as the run that wrote it would have.
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/state_container.h"

namespace fedem_terramechanics {
namespace core {

class WheelSimulation;

/// The whole simulation (rig, last report, terrain) as a state file's payload, with a fingerprint of
/// the scene that made it.
std::vector<char> simulationPayload(const WheelSimulation& sim, const std::string& scene_fingerprint);
/// That payload written to `path` atomically (state_container.h); throws Error when it cannot be.
void saveSimulationState(const std::string& path, const WheelSimulation& sim,
                         const std::string& scene_fingerprint);
/// Restores the whole simulation from `path`. Refuses (Error naming the file and what is wrong) a
/// file made from another scene, with another terrain model, or with contents that do not fit; the
/// simulation is then as it was before the call.
void loadSimulationState(const std::string& path, WheelSimulation& sim, const std::string& scene_fingerprint);

}  // namespace core
}  // namespace fedem_terramechanics
