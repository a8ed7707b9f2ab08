#include "fedem_terramechanics/core/dem/dem_state_file.h"

#include <cmath>

#include "fedem_terramechanics/core/state_container.h"

namespace fedem_terramechanics {
namespace core {
namespace {
// Every particle's state finite, its radius, mass and inertia positive.
void checkParticles(const Particles& p) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !p.angular_velocity[i].allFinite())
      throw Error("particle " + std::to_string(i) + " has a non-finite position or velocity");
    if (!(p.radius[i] > 0.0 && p.mass[i] > 0.0 && p.inertia[i] > 0.0) ||
        !std::isfinite(p.radius[i] + p.mass[i] + p.inertia[i]))
      throw Error("particle " + std::to_string(i) + " has a radius, mass or inertia that is not positive");
  }
}

}  // namespace

void writeSurfaceHistory(ByteWriter& w, const SurfaceHistory& h) {
  w.u64(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) writeVector(w, h.contacts(i));
}

SurfaceHistory readSurfaceHistory(ByteReader& r, std::size_t owners, const std::string& owner) {
  const std::uint64_t n = r.u64();
  if (n != owners && n != 0)
    throw Error("surface history for " + std::to_string(n) + " " + owner + "s, not " +
                std::to_string(owners));
  SurfaceHistory h;
  h.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto c = readVector<SurfaceContactState>(r);
    for (const SurfaceContactState& k : c)
      if (k.surface < 0 || !k.point.allFinite() || !k.shear_m.allFinite() || !k.rolling_nm.allFinite())
        throw Error("a corrupt surface contact of " + owner + " " + std::to_string(i));
    h.store(i, c);
  }
  return h;
}

void writeDemState(ByteWriter& w, const DemState& s) {
  const Particles& p = s.particles;
  w.f64(s.time_s);
  w.i64(s.step);
  w.f64(s.energy_in_j);
  writeVector(w, p.position);
  writeVector(w, p.velocity);
  writeVector(w, p.angular_velocity);
  writeVector(w, p.radius);
  writeVector(w, p.mass);
  writeVector(w, p.inertia);
  writeVector(w, p.id);
  writeVector(w, p.force);
  writeVector(w, p.torque);
  w.u64(s.forces_valid ? 1 : 0);
  writeVector(w, s.neighbors.offsets());
  writeVector(w, s.neighbors.neighborArray());
  writeVector(w, s.neighbors.builtAt());
  writeVector(w, s.neighbors.slabStarts());
  writeVector(w, s.pair_shear);
  writeVector(w, s.pair_rolling);
  writeSurfaceHistory(w, s.surface_history);
}

void saveDemState(const std::string& path, const DemSystem& dem, const std::string& fingerprint) {
  ByteWriter w;
  w.str("dem");
  w.str(fingerprint);
  writeDemState(w, dem.state());
  writeStateFile(path, w.bytes());
}

DemState readDemState(ByteReader& r) {
  DemState s;
  s.time_s = r.f64();
  s.step = r.i64();
  s.energy_in_j = r.f64();
  Particles& p = s.particles;
  p.position = readVector<Eigen::Vector3d>(r);
  const std::size_t n = p.position.size();
  p.velocity = readVector<Eigen::Vector3d>(r);
  p.angular_velocity = readVector<Eigen::Vector3d>(r);
  p.radius = readVector<double>(r);
  p.mass = readVector<double>(r);
  p.inertia = readVector<double>(r);
  p.id = readVector<std::uint32_t>(r);
  p.force = readVector<Eigen::Vector3d>(r);
  p.torque = readVector<Eigen::Vector3d>(r);
  s.forces_valid = r.u64() == 1;
  if (p.force.size() != n || p.torque.size() != n) throw Error("force arrays of the wrong length");
  if (p.velocity.size() != n || p.angular_velocity.size() != n || p.radius.size() != n ||
      p.mass.size() != n || p.inertia.size() != n || p.id.size() != n)
    throw Error("particle arrays of different lengths");
  checkParticles(p);
  auto offsets = readVector<int>(r);
  auto neighbors = readVector<int>(r);
  auto built_at = readVector<Eigen::Vector3d>(r);
  auto slabs = readVector<int>(r);
  s.pair_shear = readVector<Eigen::Vector3d>(r);
  s.pair_rolling = readVector<Eigen::Vector3d>(r);
  if (offsets.empty() && !(neighbors.empty() && built_at.empty() && slabs.empty() && s.pair_shear.empty()))
    throw Error("a neighbour list without rows");
  if (!offsets.empty() && (offsets.size() != n + 1 || std::size_t(offsets.back()) != neighbors.size() ||
                           s.pair_shear.size() != neighbors.size() || built_at.size() != n))
    throw Error("inconsistent neighbour list");
  if (!s.pair_rolling.empty() && s.pair_rolling.size() != s.pair_shear.size())
    throw Error("rolling springs for " + std::to_string(s.pair_rolling.size()) + " of " +
                std::to_string(s.pair_shear.size()) + " neighbour pairs");
  for (std::size_t i = 0; i + 1 < offsets.size(); ++i)
    if (offsets[i] > offsets[i + 1] || (i == 0 && offsets[0] != 0))
      throw Error("neighbour list rows out of order at particle " + std::to_string(i));
  for (int j : neighbors)
    if (j < 0 || std::size_t(j) >= n) throw Error("neighbour index out of range");
  // The slabs split the particles for the pair loop and the threads: from 0 to n, never descending.
  if (!offsets.empty() && (slabs.size() < 2 || slabs.front() != 0 || std::size_t(slabs.back()) != n))
    throw Error("slab starts do not span the " + std::to_string(n) + " particles");
  for (std::size_t k = 0; k + 1 < slabs.size(); ++k)
    if (slabs[k] > slabs[k + 1]) throw Error("slab starts out of order at slab " + std::to_string(k));
  s.neighbors.restore(std::move(offsets), std::move(neighbors), std::move(built_at), std::move(slabs));
  s.surface_history = readSurfaceHistory(r, n, "particle");
  return s;
}

DemState loadDemState(const std::string& path, const std::string& fingerprint) {
  const std::vector<char> payload = readStateFile(path);
  const std::string what = "DEM state file '" + path + "'";
  try {
    ByteReader r(payload, what);
    if (r.str() != "dem") throw Error("does not hold a DEM state");
    const std::string made_by = r.str();
    if (made_by != fingerprint)
      throw Error("was made with other parameters:\n    file:  " + made_by + "\n    scene: " + fingerprint);
    DemState s = readDemState(r);
    if (!r.atEnd()) throw Error("trailing data");
    return s;
  } catch (const Error& e) {
    throw Error(about(what, e.what()));
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
