#include "fedem_terramechanics/core/bed/bed_file.h"

#include <cstdio>
#include <map>
#include <sstream>

#include "fedem_terramechanics/core/dem/dem_state_file.h"
#include "fedem_terramechanics/core/rig/state_file.h"

namespace fedem_terramechanics {
namespace core {
namespace {
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string encode(const BedDescription& d) {
  std::string s = "fedem bed v1\n";
  for (const auto& kv : d) s += kv.first + "=" + kv.second + "\n";
  return s;
}
BedDescription decode(const std::string& s) {
  BedDescription d;
  std::istringstream in(s);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) d.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  }
  return d;
}
}  // namespace

BedDescription describeBed(const DemConfig& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                           const BedDescription& extra) {
  BedDescription d = {
      {"sand.youngs_modulus_pa", num(c.particle_material.youngs_modulus_pa)},
      {"sand.poisson_ratio", num(c.particle_material.poisson_ratio)},
      {"sand.density_kg_m3", num(c.particle_material.density_kg_m3)},
      {"sand_sand.friction", num(c.particle_contact.friction)},
      {"sand_sand.rolling_friction", num(c.particle_contact.rolling_friction)},
      {"sand_sand.rolling_model", rollingModelName(c.particle_contact.rolling_model)},
      {"sand_sand.rolling_damping_ratio", num(c.particle_contact.rolling_damping_ratio)},
      {"sand_sand.damping_model", dampingModelName(c.particle_contact.damping_model)},
      {"sand_sand.restitution", num(c.particle_contact.restitution)},
      {"sand_sand.normal_damping_rate_per_s", num(c.particle_contact.normal_damping_rate_per_s)},
      {"sand_sand.tangential_damping_rate_per_s", num(c.particle_contact.tangential_damping_rate_per_s)},
      {"gravity_m_s2", vec(c.gravity_m_s2)},
      {"bin.lo_m", vec(lo)},
      {"bin.hi_m", vec(hi)},
      // Raised when the engine's contact physics changes what a consolidation makes of the same
      // values (2: the rolling torque's cap cut to 1/12 of the spin-stopping torque, and the rolling
      // resistance on surfaces taken against the surface's own spin).
      {"engine.contact_physics", "2"},
  };
  d.insert(d.end(), extra.begin(), extra.end());
  return d;
}

std::string bedHash(const BedDescription& d) {
  const std::string s = encode(d);
  std::uint64_t h = 1469598103934665603ull;
  for (char ch : s) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

void saveBed(const std::string& path, const DemSystem& dem, const BedDescription& d) {
  saveDemState(path, dem, encode(d));
}

DemState loadBed(const std::string& path, const BedDescription& expected) {
  // Read the stored description first, to say which values differ. Values the scene does not name
  // (how the bed was generated) are the file's own record and do not have to match.
  const std::vector<char> payload = readStateFile(path);
  ByteReader r(payload, "bed file '" + path + "'");
  if (r.str() != "dem") throw Error("bed file '" + path + "' does not hold a DEM state");
  const std::string stored_text = r.str();
  const BedDescription stored = decode(stored_text);
  std::map<std::string, std::string> have(stored.begin(), stored.end());
  std::vector<std::string> diffs;
  for (const auto& kv : expected) {
    auto it = have.find(kv.first);
    if (it == have.end())
      diffs.push_back(kv.first + ": missing in the file (scene " + kv.second + ")");
    else if (it->second != kv.second)
      diffs.push_back(kv.first + ": file " + it->second + ", scene " + kv.second);
  }
  if (!diffs.empty()) {
    std::string m = "bed file '" + path + "' was made for another scene; differing values:";
    for (const auto& s : diffs) m += "\n  " + s;
    throw Error(m);
  }
  return loadDemState(path, stored_text);
}

BedDescription readBedDescription(const std::string& path) {
  const std::vector<char> payload = readStateFile(path);
  ByteReader r(payload, "bed file '" + path + "'");
  if (r.str() != "dem") throw Error("bed file '" + path + "' does not hold a DEM state");
  return decode(r.str());
}

}  // namespace core
}  // namespace fedem_terramechanics
