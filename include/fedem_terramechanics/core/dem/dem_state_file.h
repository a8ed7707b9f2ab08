// DEM restart files: particles with velocities and spins, the neighbour list and every contact's
// spring, in the versioned, checksummed, atomically written container of state_file.h. A restart
// from one continues bit for bit as the run that wrote it would have.
#pragma once

#include <string>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/state_container.h"

namespace fedem_terramechanics {
namespace core {

/// The evolving state into a payload (the DEM state file's body, and the DEM terrain's part of a
/// simulation's state file).
void writeDemState(ByteWriter& w, const DemState& state);
/// What writeDemState wrote; throws Error on inconsistent contents.
DemState readDemState(ByteReader& r);

/// `fingerprint` names what made the state (materials, bin, parameters); loading checks it.
void saveDemState(const std::string& path, const DemSystem& dem, const std::string& fingerprint);
/// Throws Error on a missing, truncated, corrupt, other-version or other-kind file, on a fingerprint
/// that differs (naming both), or on inconsistent contents.
DemState loadDemState(const std::string& path, const std::string& fingerprint);

}  // namespace core
}  // namespace fedem_terramechanics
