// Consolidated beds as reusable files: the DEM state (particles, velocities, spins, contact history)
// plus what shaped it, as named values: the sand's material and contact parameters, the bin, the
// generation parameters. The file's fingerprint is that list; its hash names the bed in caches.
// Loading a bed made with other values is refused with the values that differ.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fedem_terramechanics/core/dem/dem_system.h"

namespace fedem_terramechanics {
namespace core {

/// Named values, in a fixed order: "key", "value as text".
using BedDescription = std::vector<std::pair<std::string, std::string>>;

/// The description of a DEM set-up: materials, contact law, bin (box_lo, box_hi) and extras.
BedDescription describeBed(const DemConfig& dem, const Eigen::Vector3d& box_lo, const Eigen::Vector3d& box_hi,
                           const BedDescription& extra = {});
/// FNV-1a hash of the description, as 16 hex digits.
std::string bedHash(const BedDescription& description);

void saveBed(const std::string& path, const DemSystem& dem, const BedDescription& description);
/// Throws Error naming every value of `expected` that the file lacks or holds otherwise (or the file
/// problem). Values only the file names (how it was generated) need not match.
DemState loadBed(const std::string& path, const BedDescription& expected);
/// The values a bed file was made with.
BedDescription readBedDescription(const std::string& path);

}  // namespace core
}  // namespace fedem_terramechanics
