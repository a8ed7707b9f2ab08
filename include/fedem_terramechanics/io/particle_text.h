// Particle sets as plain text, one sphere per line: "x y z radius" in SI units (metres). Blank lines
// and lines starting with '#' are skipped. The exchange format for beds made by other tools.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace fedem_terramechanics {
namespace io {

struct SphereRecord {
  Eigen::Vector3d position_m;
  double radius_m;
};

/// Throws core::Error naming the file and line of the first bad record (too few numbers, not a
/// number, a non-finite value, a non-positive radius) or an empty file.
std::vector<SphereRecord> readParticleText(const std::string& path);
/// Writes with 17 significant digits (exact round trip); atomic (temporary file + rename).
void writeParticleText(const std::string& path, const std::vector<SphereRecord>& spheres);

}  // namespace io
}  // namespace fedem_terramechanics
