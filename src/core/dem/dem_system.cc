#include "fedem_terramechanics/core/dem/dem_system.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <type_traits>

#include "fedem_terramechanics/core/contact/spin_mode.h"
#include "fedem_terramechanics/core/contact/surface_contact.h"

namespace fedem_terramechanics {
namespace core {
namespace {

double seconds(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

void DemSleepConfig::validate(const std::string& path, ValidationReport& r) const {
  r.require(speed_m_s > 0.0 && std::isfinite(speed_m_s), path + ".speed_m_s", speed_m_s, "(0, inf) m/s");
  r.require(wake_speed_m_s >= speed_m_s && std::isfinite(wake_speed_m_s), path + ".wake_speed_m_s",
            wake_speed_m_s, "[speed_m_s, inf) m/s");
  r.require(rest_steps >= 1, path + ".rest_steps", rest_steps, "[1, inf)");
  r.require(wake_distance_m >= 0.0 && std::isfinite(wake_distance_m), path + ".wake_distance_m",
            wake_distance_m, "[0, inf) m");
}

void DemConfig::validate(const std::string& path, ValidationReport& r) const {
  particle_material.validate(path + ".particle_material", r);
  particle_contact.validate(path + ".particle_contact", r);
  r.require(gravity_m_s2.allFinite() && gravity_m_s2.norm() < 1e3, path + ".gravity_m_s2",
            gravity_m_s2.norm(), "|g| < 1e3");
  r.require(std::isfinite(time_step_s) && time_step_s > 0.0 && time_step_s < 1.0, path + ".time_step_s",
            time_step_s, "(0, 1)");
  r.require(std::isfinite(skin_m) && skin_m > 0.0 && skin_m < 1.0, path + ".skin_m", skin_m, "(0, 1)");
  r.require(domain_lo.allFinite() && domain_hi.allFinite() && (domain_hi.array() > domain_lo.array()).all(),
            path + ".domain", "lo/hi", "hi > lo, finite");
  r.require(rayleigh_fraction > 0.0 && rayleigh_fraction <= 10.0, path + ".rayleigh_fraction",
            rayleigh_fraction, "(0, 10]");
  r.require(steps_per_collision >= 1 && steps_per_collision <= 10000, path + ".steps_per_collision",
            steps_per_collision, "[1, 10000]");
  r.require(impact_speed_m_s > 0.0 && impact_speed_m_s < 1e4, path + ".impact_speed_m_s", impact_speed_m_s,
            "(0, 1e4)");
  r.require(guards.max_speed_m_s > 0.0, path + ".guards.max_speed_m_s", guards.max_speed_m_s, "(0, inf)");
  r.require(guards.max_overlap_fraction > 0.0 && guards.max_overlap_fraction <= 1.0,
            path + ".guards.max_overlap_fraction", guards.max_overlap_fraction, "(0, 1]");
  r.require(guards.max_surface_overlap_fraction > 0.0 && guards.max_surface_overlap_fraction <= 1.0,
            path + ".guards.max_surface_overlap_fraction", guards.max_surface_overlap_fraction, "(0, 1]");
  r.require(guards.max_energy_gain_fraction > 0.0, path + ".guards.max_energy_gain_fraction",
            guards.max_energy_gain_fraction, "(0, inf)");
  r.require(guards.checkpoint_interval_steps >= 1, path + ".guards.checkpoint_interval_steps",
            guards.checkpoint_interval_steps, "[1, inf)");
  sleep.validate(path + ".sleep", r);
}

DemSystem::DemSystem(const DemConfig& c)
    : config_(c),
      particle_law_(ContactLaw::make(c.particle_material, c.particle_material, c.particle_contact)) {
  ValidationReport r;
  c.validate("dem", r);
  r.throwIfAny();
  state_.neighbors = NeighborList(c.skin_m);
}

int DemSystem::addSurface(std::shared_ptr<MeshSurface> s, const Material& m, const ContactPairParams& c,
                          const Eigen::Vector3d& ref) {
  DemSurface d;
  d.surface = std::move(s);
  d.law = ContactLaw::make(config_.particle_material, m, c);
  d.reference_point = ref;
  surfaces_.push_back(d);
  return int(surfaces_.size()) - 1;
}

DemTimeScales DemSystem::timeScales() const {
  DemTimeScales t;
  const Particles& p = state_.particles;
  if (p.size() == 0) return t;
  const double r = *std::min_element(p.radius.begin(), p.radius.end());
  const Material& m = config_.particle_material;
  t.rayleigh_s =
      M_PI * r * std::sqrt(m.density_kg_m3 / m.shearModulus()) / (0.1631 * m.poisson_ratio + 0.8766);
  const double mass = m.density_kg_m3 * 4.0 / 3.0 * M_PI * r * r * r;
  const double m_eff = 0.5 * mass, r_eff = 0.5 * r, e_star = particle_law_.e_star_pa;
  t.hertz_s = 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * config_.impact_speed_m_s), 0.2);
  t.spin_mode_s =
      forceChainSpinStepUpTo(particle_law_, r, m.density_kg_m3, config_.guards.max_overlap_fraction);
  t.max_time_step_s =
      std::min(config_.rayleigh_fraction * t.rayleigh_s, t.hertz_s / config_.steps_per_collision);
  return t;
}

std::vector<std::string> DemSystem::setUpWarnings() const {
  std::vector<std::string> w;
  const DemTimeScales t = timeScales();
  if (t.spin_mode_s > 0.0 && config_.time_step_s > t.spin_mode_s) {
    std::ostringstream s;
    s << "dem time step " << config_.time_step_s << " s is above the force-chain spin limit " << t.spin_mode_s
      << " s: the spin of the smallest sphere held by " << kForceChainContacts << " like spheres at up to "
      << config_.guards.max_overlap_fraction * 100.0
      << " % overlap would grow (core/contact/spin_mode.h); the guards stop the run if it does";
    w.push_back(s.str());
  }
  return w;
}

void DemSystem::prepare() {
  const Particles& p = state_.particles;
  ValidationReport r;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(p.radius[i] > 0.0) || !std::isfinite(p.radius[i])) {
      r.add("particle " + std::to_string(p.id[i]) + ": radius " + std::to_string(p.radius[i]) +
            " is not positive");
    } else if (!p.position[i].allFinite() || !p.velocity[i].allFinite() ||
               !p.angular_velocity[i].allFinite()) {
      r.add("particle " + std::to_string(p.id[i]) + ": non-finite position or velocity");
    } else if ((p.position[i].array() < config_.domain_lo.array()).any() ||
               (p.position[i].array() > config_.domain_hi.array()).any()) {
      std::ostringstream s;
      s << "particle " << p.id[i] << " at (" << p.position[i].transpose() << ") is outside the domain";
      r.add(s.str());
    }
    if (r.problems().size() > 20) break;
  }
  r.throwIfAny();
  const DemTimeScales t = timeScales();
  if (config_.time_step_s > t.max_time_step_s && !config_.allow_unstable_time_step) {
    std::ostringstream s;
    s << "dem time step " << config_.time_step_s << " s exceeds the stability limit: Rayleigh time "
      << t.rayleigh_s << " s (x " << config_.rayleigh_fraction << "), Hertz collision time " << t.hertz_s
      << " s at " << config_.impact_speed_m_s << " m/s (/ " << config_.steps_per_collision
      << " steps); largest allowed step " << t.max_time_step_s
      << " s. A softer modulus or a smaller step is the cure; allow_unstable_time_step "
      << "overrides the check";
    throw ConfigError({s.str()});
  }
  if (state_.surface_history.size() != p.size()) state_.surface_history.resize(p.size());
  if (state_.step == 0 && state_.energy_in_j == 0.0) {
    state_.energy_in_j = p.kineticEnergy();
    measure_elastic_ = true;
  }
  prepared_ = true;
  checkpoint_ = state_;
}

void DemSystem::resetEnergyBudget() {
  state_.energy_in_j = state_.particles.kineticEnergy();
  measure_elastic_ = true;  // counted at the next force evaluation
}

void DemSystem::setState(DemState s) {
  state_ = std::move(s);
  pair_live_.clear();  // made again from the springs
  const std::size_t n = state_.particles.size();
  if (state_.particles.force.size() != n || state_.particles.torque.size() != n) state_.forces_valid = false;
  clearSurfaceLists();  // they follow the particle order: rebuild them
  rest_steps_.clear();  // a restart wakes everyone
  prepared_ = false;
}

void DemSystem::setActiveRegion(const Eigen::AlignedBox3d& box) {
  region_on_ = !box.isEmpty();
  region_ = box;
}

void DemSystem::clearActiveRegion() { region_on_ = false; }

void DemSystem::setParticleContact(const ContactPairParams& contact) {
  ValidationReport r;
  contact.validate("sand_sand", r);
  r.throwIfAny();
  config_.particle_contact = contact;
  particle_law_ = ContactLaw::make(config_.particle_material, config_.particle_material, contact);
}

int DemSystem::teamSize(std::size_t n) { return n > 4096 ? omp_get_max_threads() : 1; }

const ThreadPartition& DemSystem::partitionFor(std::size_t n) {
  const int team = teamSize(n);
  if (partition_.parts() != team || partition_.particleCount() != n) partition_.even(n, team);
  return partition_;
}

void DemSystem::updateActive() {
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  const DemSleepConfig& sleep = config_.sleep;
  sleeping_count_ = 0;
  if (!region_on_ && !sleep.enabled) {
    if (active_.size() != n || active_count_ != n) active_.assign(n, 1);
    active_count_ = n;
    return;
  }
  if (sleep.enabled && rest_steps_.size() != n) rest_steps_.assign(n, 0);
  // Sleeping: the moving surfaces' world boxes, grown by the wake distance (their sand stays awake).
  std::vector<Eigen::AlignedBox3d> moving;
  for (std::size_t si = 0; si < surfaces_.size() && sleep.enabled; ++si) {
    const MeshSurface& m = *surfaces_[si].surface;
    if (m.angularVelocity().squaredNorm() == 0.0 && m.velocityAt(m.pose().translation()).squaredNorm() == 0.0)
      continue;
    Eigen::AlignedBox3d world = m.worldBounds();
    world.min().array() -= sleep.wake_distance_m;
    world.max().array() += sleep.wake_distance_m;
    moving.push_back(world);
  }
  const std::uint32_t asleep_after = std::uint32_t(sleep.rest_steps);
  std::uint32_t* rest = sleep.enabled ? rest_steps_.data() : nullptr;
  active_.resize(n);
  std::size_t count = 0, sleeping = 0;
  const ThreadPartition& part = partitionFor(n);
#pragma omp parallel num_threads(part.parts()) reduction(+ : count, sleeping) if (part.parts() > 1)
  for (int t = omp_get_thread_num(); t < part.parts(); t += omp_get_num_threads())
    for (std::size_t i = part.particleBegin(t); i < part.particleBegin(t + 1); ++i) {
      const bool in_region = !region_on_ || region_.contains(p.position[i]);
      bool asleep = false;
      if (rest && in_region) {
        for (const auto& box : moving)
          if (box.contains(p.position[i])) rest[i] = 0;
        asleep = rest[i] >= asleep_after;
      }
      active_[i] = in_region && !asleep ? 1 : 0;
      count += active_[i];
      sleeping += asleep;
    }
  active_count_ = count;
  sleeping_count_ = sleeping;
}

void DemSystem::rebuildNeighbors(const std::vector<std::uint8_t>* keep) {
  pair_live_.clear();  // the entries change: made again from the springs
  DemState& s = state_;
  Particles& p = s.particles;
  const std::size_t n = p.size();
  // Springs of the old list, keyed by particle identity (stable under re-sorting).
  struct Spring {
    std::uint32_t a, b;
    Eigen::Vector3d shear, rolling;
  };
  const bool has_rolling = s.pair_rolling.size() == s.pair_shear.size() && !s.pair_rolling.empty();
  std::vector<Spring> springs;
  for (std::size_t i = 0; i < n && !s.pair_shear.empty(); ++i)
    for (int k = s.neighbors.begin(i); k < s.neighbors.begin(i + 1); ++k) {
      const Eigen::Vector3d rolling = has_rolling ? s.pair_rolling[k] : Eigen::Vector3d::Zero();
      if (s.pair_shear[k].squaredNorm() > 0.0 || rolling.squaredNorm() > 0.0)
        springs.push_back({p.id[i], p.id[s.neighbors.neighbor(k)], s.pair_shear[k], rolling});
    }
  // Re-sort in cell order, then build the new list on the sorted particles, on a grid over the
  // particles' bounds (within the domain: a stray particle must not blow the grid up).
  Eigen::Vector3d lo = config_.domain_hi, hi = config_.domain_lo;
  for (const auto& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  lo = lo.cwiseMax(config_.domain_lo);
  hi = hi.cwiseMin(config_.domain_hi).cwiseMax(lo);
  std::vector<int> order = s.neighbors.cellOrder(p, lo, hi);
  if (keep)
    order.erase(std::remove_if(order.begin(), order.end(), [&](int i) { return !(*keep)[i]; }), order.end());
  p.permute(order);
  s.surface_history.permute(order);
  if (rest_steps_.size() == n) {
    std::vector<std::uint32_t> rest(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) rest[k] = rest_steps_[std::size_t(order[k])];
    rest_steps_.swap(rest);
  } else {
    rest_steps_.clear();
  }
  s.neighbors.build(p, lo, hi);
  resortSurfaceLists(order, n);
  s.pair_shear.assign(s.neighbors.pairCount(), Eigen::Vector3d::Zero());
  if (has_rolling) s.pair_rolling.assign(s.neighbors.pairCount(), Eigen::Vector3d::Zero());
  if (springs.empty()) return;
  const std::size_t kept = p.size();  // fewer than n when particles were dropped
  std::uint32_t max_id = 0;
  for (const Spring& sp : springs) max_id = std::max({max_id, sp.a, sp.b});
  for (auto id : p.id) max_id = std::max(max_id, id);
  std::vector<int> index_of(std::size_t(max_id) + 1, -1);
  for (std::size_t i = 0; i < kept; ++i) index_of[p.id[i]] = int(i);
  springs.erase(std::remove_if(springs.begin(), springs.end(),
                               [&](const Spring& sp) { return index_of[sp.a] < 0 || index_of[sp.b] < 0; }),
                springs.end());  // the contacts of dropped particles go with them
  // Each spring into its pair's entry of the new list (rows are sorted: a binary search; every
  // pair is listed once, so no two springs write one entry).
  const std::vector<int>& rows = s.neighbors.offsets();
  const std::vector<int>& cols = s.neighbors.neighborArray();
#pragma omp parallel for schedule(static) if (springs.size() > 4096)
  for (std::size_t q = 0; q < springs.size(); ++q) {
    const Spring& sp = springs[q];
    const int ia = index_of[sp.a], ib = index_of[sp.b];
    const int first = std::min(ia, ib), second = std::max(ia, ib);
    const auto row_begin = cols.begin() + rows[std::size_t(first)],
               row_end = cols.begin() + rows[std::size_t(first) + 1];
    const auto it = std::lower_bound(row_begin, row_end, second);
    if (it == row_end || *it != second) continue;  // the pair is no longer listed: its spring goes
    const std::size_t k = std::size_t(it - cols.begin());
    // Both springs are those of the pair's second body relative to its first: they change sign when
    // the pair's order flips.
    s.pair_shear[k] = ia > ib ? Eigen::Vector3d(-sp.shear) : sp.shear;
    if (has_rolling) s.pair_rolling[k] = ia > ib ? Eigen::Vector3d(-sp.rolling) : sp.rolling;
  }
}

void DemSystem::clearSurfaceLists() {
  ++surf_generation_;
  for (auto& list : surf_lists_) list.clear();
  surf_synced_.assign(surf_synced_.size(), 0);
  surf_ref_.clear();
}

void DemSystem::rebuildSurfaceLists() {
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  surf_lists_.resize(surfaces_.size());
  surf_synced_.resize(surfaces_.size(), 0);
  std::vector<std::size_t> todo;
  for (std::size_t si = 0; si < surfaces_.size(); ++si)
    if (!surf_lists_[si].valid(n) ||
        surfaces_[si].surface->displacementSince(surf_lists_[si].builtPose()) > 0.5 * config_.skin_m)
      todo.push_back(si);
  // Made between re-sorts: each reach grows by how far the particle already is from where the pair
  // list was built (it may stray another half skin, in any direction, before the next re-sort).
  const std::vector<Eigen::Vector3d>& built_at = state_.neighbors.builtAt();
  for (std::size_t si : todo)
    surf_lists_[si].build(*surfaces_[si].surface, p, config_.skin_m, nullptr, &built_at);
  if (!todo.empty()) ++surf_generation_;
  if (!todo.empty() && todo.size() == surfaces_.size()) {
    surf_ref_ = p.position;  // every list made here and now
    surf_synced_.assign(surfaces_.size(), 1);
  } else {
    for (std::size_t si : todo) surf_synced_[si] = 0;  // made at other positions than the rest
  }
}

void DemSystem::resortSurfaceLists(const std::vector<int>& order, std::size_t n_old) {
  ++surf_generation_;
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  surf_lists_.resize(surfaces_.size());
  surf_synced_.resize(surfaces_.size(), 0);
  // A particle keeps its entries of a fixed surface when it has not moved half the skin since they were
  // made (at surf_ref_): until the next re-sort it moves at most another half skin, so whatever it can
  // touch is within radius + skin of where they were made. The others are searched again.
  const bool have_ref = surf_ref_.size() == n_old;
  std::vector<std::uint8_t> keep(n, 0);
  if (have_ref) {
    std::vector<Eigen::Vector3d> ref(n);
    for (std::size_t k = 0; k < n; ++k) ref[k] = surf_ref_[std::size_t(order[k])];
    surf_ref_.swap(ref);
    const double limit2 = 0.25 * config_.skin_m * config_.skin_m;
    for (std::size_t k = 0; k < n; ++k) keep[k] = (p.position[k] - surf_ref_[k]).squaredNorm() <= limit2;
  }
  std::vector<std::uint8_t> carried(surfaces_.size(), 0);
  bool any_carried = false;
  for (std::size_t si = 0; si < surfaces_.size(); ++si) {
    const MeshSurface& m = *surfaces_[si].surface;
    SurfaceNeighborList previous = std::move(surf_lists_[si]);
    surf_lists_[si] = SurfaceNeighborList();
    const SurfaceNeighborList::Carry carry{previous, order, keep};
    // Only lists whose every entry was made at surf_ref_, of a surface that has not moved since.
    const bool can =
        have_ref && surf_synced_[si] && previous.valid(n_old) && SurfaceNeighborList::canCarry(m, carry);
    surf_lists_[si].build(m, p, config_.skin_m, can ? &carry : nullptr);
    carried[si] = can;
    any_carried = any_carried || can;
  }
  if (!any_carried) {
    surf_ref_ = p.position;
    surf_synced_.assign(surfaces_.size(), 1);
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k]) surf_ref_[k] = p.position[k];
  surf_synced_ = carried;  // the lists made afresh here hold entries made at other positions
}

SecondKickContext DemSystem::secondKickContext() {
  SecondKickContext c;
  c.half_dt = 0.5 * config_.time_step_s;
  c.lo = config_.domain_lo.array();
  c.hi = config_.domain_hi.array();
  c.remove_escaped = config_.guards.remove_escaped;
  c.rest =
      config_.sleep.enabled && rest_steps_.size() == state_.particles.size() ? rest_steps_.data() : nullptr;
  c.rest_speed2 = config_.sleep.speed_m_s * config_.sleep.speed_m_s;
  c.rest_cap = std::uint32_t(config_.sleep.rest_steps);
  return c;
}

void DemSystem::pairsOfSlab(int s, ThreadScratch& scratch, double wake_speed2, int& contacts,
                            double& max_overlap) {
  DemState& st = state_;
  Particles& p = st.particles;
  const NeighborList& nl = st.neighbors;
  const int* neighbours = nl.neighbors();
  const int* owners = nl.owners();
  const std::uint8_t* act = active_.data();
  const ContactLaw& law = particle_law_;
  const double dt = config_.time_step_s;
  const double e_star = law.e_star_pa;
  const bool measure_elastic = measure_elastic_;
  Eigen::Vector3d* shear = st.pair_shear.data();
  Eigen::Vector3d* rolling_spring = law.rollingSpring() ? st.pair_rolling.data() : nullptr;
  std::uint8_t* live = pair_live_.data();
  const std::vector<std::uint8_t>& slab_all_active = step_scratch_.slab_all_active;
  double& elastic = step_scratch_.elastic_by_slab[std::size_t(s)];
  PairBatch& batch = scratch.batch;
  std::vector<int>& opened = scratch.opened;
  batch.clear();
  // Adds the batch's forces in list order, then empties it.
  auto flush = [&]() {
    if (wake_speed2 > 0.0) {
      // A sleeping particle touched by a fast awake one wakes at the next step.
      for (std::size_t c = 0; c < batch.size; ++c) {
        const int i = batch.i[c], j = batch.j[c];
        if (act[i] == act[j]) continue;
        const int a = act[i] ? i : j;
        const double r2 = p.radius[a] * p.radius[a];
        if (p.velocity[a].squaredNorm() > wake_speed2 ||
            p.angular_velocity[a].squaredNorm() * r2 > wake_speed2)
          scratch.wake.push_back(act[i] ? j : i);
      }
    }
    const bool rolling = law.rolling_friction > 0.0;
    PairBlock& out = scratch.block;
    // (Through local pointers and a local maximum: through the vectors and the captured
    // reference, each force store, an SSE store that may alias anything, made the compiler
    // reload them all.)
    Eigen::Vector3d* const force = p.force.data();
    Eigen::Vector3d* const torque = p.torque.data();
    const int* const bi = batch.i.data();
    const int* const bj = batch.j.data();
    double overlap_max = max_overlap;
    for (std::size_t first = 0; first < batch.size;) {
      const std::size_t m =
          evaluatePairBlock(law, p, dt, batch, first, batch.size - first, out, shear, rolling_spring);
      for (std::size_t c = 0; c < m; ++c) {
        const int i = bi[first + c], j = bj[first + c];
        const Eigen::Vector3d f(out.fx[c], out.fy[c], out.fz[c]);
        const Eigen::Vector3d nxf(out.cx[c], out.cy[c], out.cz[c]);
        force[j] += f;
        force[i] -= f;
        torque[j] -= out.arm_j[c] * nxf;
        torque[i] -= out.arm_i[c] * nxf;
        if (rolling) {
          const Eigen::Vector3d m_r(out.mx[c], out.my[c], out.mz[c]);
          torque[i] += m_r;
          torque[j] -= m_r;
        }
        overlap_max = std::max(overlap_max, out.overlap_frac[c]);
        if (measure_elastic) {
          const double overlap = out.overlap_frac[c] * std::min(p.radius[i], p.radius[j]);
          elastic += hertzElasticEnergy(e_star, out.r_eff[c], overlap);
        }
      }
      first += m;
    }
    max_overlap = overlap_max;
    contacts += int(batch.size);
    batch.clear();
  };
  // The slab's entries in chunks: gather the touching pairs, forget the opened springs, evaluate
  // and add. Where every sphere of this slab and the next (which holds all their neighbours) is
  // active, no pair needs its flags looked at.
  const std::uint8_t* held =
      slab_all_active[std::size_t(s)] && slab_all_active[std::size_t(s) + 1] ? nullptr : act;
  const int k_end = nl.begin(std::size_t(nl.slabBegin(s + 1)));
  constexpr int kChunk = 256;
  batch.reserve(std::size_t(kChunk + kGatherSlack));
  if (opened.size() < std::size_t(kChunk + kGatherSlack)) opened.resize(std::size_t(kChunk + kGatherSlack));
  for (int k = nl.begin(std::size_t(nl.slabBegin(s))); k < k_end; k += kChunk) {
    const std::size_t n_opened = gatherTouchingPairs(owners, neighbours, k, std::min(k + kChunk, k_end), p,
                                                     held, batch, opened.data(), live);
    forgetSprings(opened.data(), n_opened, shear);
    if (rolling_spring) forgetSprings(opened.data(), n_opened, rolling_spring);
    flush();
  }
}

void DemSystem::surfacesOfSlab(int s, ThreadScratch& scratch, double& max_surface_overlap) {
  DemState& st = state_;
  Particles& p = st.particles;
  const NeighborList& nl = st.neighbors;
  const std::uint8_t* act = active_.data();
  const int n_surf = int(surfaces_.size());
  const double dt = config_.time_step_s;
  const double surface_limit = config_.guards.max_surface_overlap_fraction;
  const bool measure_elastic = measure_elastic_;
  std::vector<SurfaceTally>& tally = step_scratch_.tally;
  double& elastic = step_scratch_.elastic_by_slab[std::size_t(nl.slabCount() + s)];
  std::vector<SurfaceHit>& hits = scratch.hits;
  std::vector<SurfaceContactState>& current = scratch.current;
  // A cursor into each surface's list (ordered by particle), walked along with i.
  std::vector<int>& cursor = scratch.cursor;
  cursor.resize(surf_lists_.size());
  for (int si = 0; si < n_surf; ++si) cursor[si] = surf_lists_[si].firstEntryFrom(nl.slabBegin(s));
  // Whether surface si's list names particle i at its cursor.
  const auto names = [&](int si, int i) {
    return cursor[si] < surf_lists_[si].entryCount() && surf_lists_[si].particle(cursor[si]) == i;
  };
  SurfaceContactState recalled;  // a contact's history, recalled (unless it is updated in place)
  // The next particle any list names (the rest of the slab only forget contacts that have ended).
  const auto next_listed = [&] {
    int next = std::numeric_limits<int>::max();
    for (int si = 0; si < n_surf; ++si)
      if (cursor[si] < surf_lists_[si].entryCount())
        next = std::min(next, surf_lists_[si].particle(cursor[si]));
    return next;
  };
  int next = next_listed();
  const int slab_end = nl.slabBegin(s + 1);
  for (int i = nl.slabBegin(s); i < slab_end; ++i) {
    if (i < next) {
      // A run of particles no list names: their ended contacts forgotten (none to forget since
      // the lists were last looked through).
      const int stop = std::min(next, slab_end);
      for (int k = i; k < stop && forget_unlisted_; ++k)
        if (act[k] && !st.surface_history.contacts(k).empty()) {
          current.clear();
          st.surface_history.store(k, current);
        }
      i = stop - 1;
      continue;
    }
    const bool active = act[i] != 0;  // frozen: its surface contacts and their history stay as they are
    if (active) current.clear();
    // One list naming the particle, one hit, one stored contact (a grain resting on a wall, the usual
    // case): that contact is updated in place.
    int naming = 0;
    for (int si = 0; si < n_surf; ++si) naming += names(si, i);
    bool updated_in_place = false;
    for (int si = 0; si < n_surf; ++si) {
      if (!names(si, i)) continue;
      const SurfaceNeighborList& list = surf_lists_[si];
      const int e = cursor[si]++;
      if (!active) continue;
      const DemSurface& surf = surfaces_[si];
      hits.clear();
      surf.surface->findContactsAmong(p.position[i], p.radius[i], list.triangles(e), list.triangleCount(e),
                                      hits);
      SurfaceContactState* const sole =
          naming == 1 && hits.size() == 1 ? st.surface_history.sole(i) : nullptr;
      for (const auto& h : hits) {
        // Surface = body i of the law (a sphere of infinite radius), particle = body j.
        const Eigen::Vector3d rj = h.point - p.position[i];
        const Eigen::Vector3d v_surf = surf.surface->velocityAt(h.point);
        const Eigen::Vector3d v_rel = p.velocity[i] + p.angular_velocity[i].cross(rj) - v_surf;
        if (sole)
          SurfaceHistory::recallSole(*sole, si, h.point, 0.5 * p.radius[i]);
        else
          recalled = st.surface_history.recallState(i, si, h.point, 0.5 * p.radius[i]);
        SurfaceContactState& past = sole ? *sole : recalled;
        const SurfaceContactForce c = evaluateSurfaceContact(
            surf.law, p.radius[i], p.mass[i], p.inertia[i], h.overlap_m, h.normal, v_rel,
            surf.surface->angularVelocity() - p.angular_velocity[i], past.shear_m, past.rolling_nm, dt);
        const ContactForce& f = c.law;
        p.force[i] += f.force_on_j;
        p.torque[i] += rj.cross(f.force_on_j);
        if (surf.law.rolling_friction > 0.0) p.torque[i] -= c.rolling_on_surface;
        past.point = h.point;
        past.surface = si;
        if (sole)
          updated_in_place = true;
        else
          current.push_back(past);
        SurfaceTally& t = tally[std::size_t(s) * n_surf + si];
        t.force -= f.force_on_j;
        t.torque -= (h.point - surf.reference_point).cross(f.force_on_j);
        if (-f.force_on_j.x() > 0.0)
          t.gross -= f.force_on_j.x();
        else
          t.resistance -= f.force_on_j.x();
        t.power += f.force_on_j.dot(v_surf);  // work the moving surface does on the sand
        ++t.contacts;
        max_surface_overlap = std::max(max_surface_overlap, h.overlap_m / p.radius[i]);
        if (h.overlap_m > surface_limit * p.radius[i]) t.too_deep.push_back(i);
        if (measure_elastic) elastic += hertzElasticEnergy(surf.law.e_star_pa, p.radius[i], h.overlap_m);
      }
    }
    if (active && !updated_in_place && (!current.empty() || !st.surface_history.contacts(i).empty()))
      st.surface_history.store(i, current);
    next = next_listed();
  }
}

void DemSystem::computeForces(bool initialised, double max_disp2, SecondKickSums* kick) {
  DemState& st = state_;
  Particles& p = st.particles;
  const std::size_t n = p.size();
  auto t0 = std::chrono::steady_clock::now();
  const double half_skin = 0.5 * config_.skin_m;
  const bool rebuild = max_disp2 < 0.0
                           ? st.neighbors.needsRebuild(p)
                           : (!(max_disp2 <= half_skin * half_skin) || st.neighbors.builtAt().size() != n);
  if (rebuild) rebuildNeighbors();
  rebuildSurfaceLists();
  updateActive();  // after a re-sort, and for positions that have just drifted
  const std::uint8_t* act = active_.data();
  timings_.neighbor_s += seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const NeighborList& nl = st.neighbors;
  const int slabs = nl.slabCount();
  // Slabs without an active sphere (the bed outside the active region, asleep): their pairs, with
  // their own and the next slab's spheres, are all between held spheres and exert nothing: skipped.
  // Where a slab and the next hold active spheres only, the gather need not look at any flag.
  std::vector<std::uint8_t>& slab_active = step_scratch_.slab_active;
  slab_active.assign(std::size_t(std::max(slabs, 0)) + 1, 0);
  std::vector<std::uint8_t>& slab_all_active = step_scratch_.slab_all_active;
  slab_all_active.assign(std::size_t(std::max(slabs, 0)) + 1, 1);
  // The threads' shares, by each slab's work: its list entries and its active spheres (pairs, walls,
  // kicks), and a little for each held one (its kicks only).
  std::vector<double>& slab_work = step_scratch_.slab_work;
  slab_work.assign(std::size_t(std::max(slabs, 0)), 0.0);
  const bool all_active = active_count_ == n;  // (updateActive's count: no flag to look at)
  for (int s = 0; s < slabs; ++s) {
    const int count = nl.slabBegin(s + 1) - nl.slabBegin(s);
    int active = all_active ? count : 0;
    for (int i = nl.slabBegin(s); i < nl.slabBegin(s + 1) && !all_active; ++i) active += act[i];
    slab_active[std::size_t(s)] = active > 0;
    slab_all_active[std::size_t(s)] = active == count;
    const int entries = nl.begin(std::size_t(nl.slabBegin(s + 1))) - nl.begin(std::size_t(nl.slabBegin(s)));
    slab_work[std::size_t(s)] = (active > 0 ? entries : 0) + 2.0 * active + 0.2 * (count - active);
  }
  if (slabs > 0)
    partition_.balance(slab_work, nl.slabStarts(), teamSize(n));
  else
    partition_.even(n, teamSize(n));
  const ThreadPartition& part = partition_;
  if (!initialised) {
    const Eigen::Vector3d g = config_.gravity_m_s2;
#pragma omp parallel num_threads(part.parts()) if (part.parts() > 1)
    for (int t = omp_get_thread_num(); t < part.parts(); t += omp_get_num_threads())
      for (std::size_t i = part.particleBegin(t); i < part.particleBegin(t + 1); ++i) {
        p.force[i] = p.mass[i] * g;
        p.torque[i].setZero();
      }
  }
  int contacts = 0;
  double max_overlap = 0.0;
  // Sums that enter the state (the energy put in) are kept per slab and added in slab order, so that
  // they, like the trajectories, do not depend on the thread count.
  std::vector<double>& elastic_by_slab = step_scratch_.elastic_by_slab;
  elastic_by_slab.assign(2 * std::size_t(std::max(slabs, 0)), 0.0);
  // The first evaluation after prepare() counts the elastic energy stored in initial overlaps: it
  // is energy put into the system, like the initial motion.
  const bool measure_elastic = measure_elastic_;
  const ContactLaw& law = particle_law_;
  if (law.rollingSpring() && st.pair_rolling.size() != st.pair_shear.size())
    st.pair_rolling.assign(st.pair_shear.size(), Eigen::Vector3d::Zero());  // the law has just got them
  if (!law.rollingSpring()) st.pair_rolling.clear();
  // Which entries may hold a spring: made from the springs whenever the list or the state is new (and
  // on a first evaluation), kept up by the gather between.
  if (!initialised || pair_live_.size() != st.pair_shear.size())
    liveFlagsFromSprings(st.pair_shear, law.rollingSpring() ? &st.pair_rolling : nullptr, pair_live_);
  if (scratch_.size() < std::size_t(omp_get_max_threads())) scratch_.resize(omp_get_max_threads());
  const double wake_speed2 = config_.sleep.enabled && sleeping_count_ > 0
                                 ? config_.sleep.wake_speed_m_s * config_.sleep.wake_speed_m_s
                                 : 0.0;
  // Surfaces: each particle only writes itself; the surfaces' sums are kept per slab, added in order.
  const int n_surf = int(surfaces_.size());
  double max_surface_overlap = 0.0;
  std::vector<SurfaceTally>& tally = step_scratch_.tally;
  tally.assign(std::size_t(std::max(slabs, 1)) * std::max(n_surf, 1), SurfaceTally{});
  double ke = 0.0, v2max = 0.0;
  int bad = 0, escaped = 0;
  const SecondKickContext kc = secondKickContext();
  // A particle no surface list names has no surface contacts to forget once they have been looked
  // through for the present lists, unless it was frozen then (a frozen particle keeps its contacts,
  // and may have thawed since: a region moved or cleared, a sleeper woken).
  forget_unlisted_ = forgotten_generation_ != surf_generation_ || frozen_when_forgotten_;
  double pair_end_s = 0.0;  // when the pairs were done (the surfaces' share of the time follows)
  // What each part's slabs took (their pairs, surfaces and kicks), whoever worked on them, by worker
  // (slab_claims.h): from it the partition learns.
  std::vector<double>& part_seconds = step_scratch_.part_seconds;
  part_seconds.assign(std::size_t(part.parts()) * std::size_t(part.parts()), 0.0);
  slab_claims_.resize(slabs);
  const std::uint64_t even_token = slab_claims_.newPhase(), odd_token = slab_claims_.newPhase(),
                      surface_token = slab_claims_.newPhase();
  // One team for the pairs and the surfaces. The even slabs, then (after all threads are done) the odd
  // ones; then (after all are done again) the surfaces and kicks of every slab; each thread its own
  // slabs first (slab_claims.h).
#pragma omp parallel num_threads(part.parts()) reduction(+ : contacts, ke, bad, escaped) \
    reduction(max : max_overlap, max_surface_overlap, v2max) if (part.parts() > 1)
  {
    ThreadScratch& scratch = scratch_[std::size_t(omp_get_thread_num())];
    for (int parity = 0; parity < 2; ++parity) {
      forEachClaimedSlab(part, parity, slab_claims_, parity == 0 ? even_token : odd_token, part_seconds,
                         [&](int s) {
                           if (slab_active[std::size_t(s)] || slab_active[std::size_t(s) + 1])
                             pairsOfSlab(s, scratch, wake_speed2, contacts, max_overlap);
                         });
#pragma omp barrier
    }
    // The sleepers touched by fast spheres wake (their counters reset before the kicks read them: all
    // wait here); without sleepers there are none, and the barrier above is enough.
    if (wake_speed2 > 0.0) {
#pragma omp single
      for (auto& scratch : scratch_) {
        for (int b : scratch.wake) rest_steps_[std::size_t(b)] = 0;
        scratch.wake.clear();
      }
    }
#pragma omp master
    pair_end_s = seconds(t0);
    if (n_surf > 0 || kick) {
      SecondKickSums mine;
      forEachClaimedSlab(part, -1, slab_claims_, surface_token, part_seconds, [&](int s) {
        // (Held spheres keep their surface contacts as they are.)
        if (slab_active[std::size_t(s)] && n_surf > 0) surfacesOfSlab(s, scratch, max_surface_overlap);
        // The slab's second kicks, in one pass: a particle's surface forces depend on nothing but
        // itself and the surfaces, so kicking each as soon as its forces were complete (a call per
        // listed particle and per run between them) gave the same numbers, in more pieces.
        if (kick)
          secondHalfKick(p, std::size_t(nl.slabBegin(s)), std::size_t(nl.slabBegin(s + 1)), act, kc, mine);
      });
      ke += mine.ke;
      v2max = std::max(v2max, mine.v2max);
      bad += mine.bad;
      escaped += mine.escaped;
    }
  }
  timings_.pair_s += pair_end_s;
  if (n_surf > 0) {
    forgotten_generation_ = surf_generation_;
    frozen_when_forgotten_ = active_count_ < n;
  }
  std::vector<double>& busy = step_scratch_.busy;
  busy.assign(std::size_t(part.parts()), 0.0);
  for (std::size_t w = 0; w < busy.size(); ++w)
    for (std::size_t t = 0; t < busy.size(); ++t) busy[t] += part_seconds[w * busy.size() + t];
  partition_.learn(busy);
  if (kick && slabs <= 0) {  // (no list: no particles)
    SecondKickSums mine;
    secondHalfKick(p, 0, n, act, kc, mine);
    ke += mine.ke, v2max = std::max(v2max, mine.v2max), bad += mine.bad, escaped += mine.escaped;
  }
  if (kick) *kick = SecondKickSums{ke, v2max, bad, escaped};
  surface_power_w_ = 0.0;
  for (int si = 0; si < n_surf; ++si) {
    DemSurface& d = surfaces_[si];
    d.force_n.setZero();
    d.torque_nm.setZero();
    d.gross_traction_n = d.resistance_n = 0.0;
    d.contacts = 0;
    for (int s = 0; s < slabs; ++s) {
      const SurfaceTally& t = tally[std::size_t(s) * n_surf + si];
      d.force_n += t.force;
      d.torque_nm += t.torque;
      d.gross_traction_n += t.gross;
      d.resistance_n += t.resistance;
      d.contacts += t.contacts;
      surface_power_w_ += t.power;
    }
  }
  too_deep_.clear();
  for (const SurfaceTally& t : tally) too_deep_.insert(too_deep_.end(), t.too_deep.begin(), t.too_deep.end());
  pair_contacts_ = contacts;
  if (measure_elastic) {
    double elastic = 0.0;
    for (double e : elastic_by_slab) elastic += e;
    state_.energy_in_j += elastic;
  }
  measure_elastic_ = false;
  max_overlap_fraction_ = max_overlap;
  max_surface_overlap_fraction_ = max_surface_overlap;
  timings_.surface_s += seconds(t0) - pair_end_s;
  state_.forces_valid = true;
}

void DemSystem::step() {
  if (!prepared_) prepare();
  Particles& p = state_.particles;
  const std::size_t n = p.size();
  const double dt = config_.time_step_s;
  if (!state_.forces_valid) computeForces(false, -1.0);
  auto t0 = std::chrono::steady_clock::now();
  const Eigen::Vector3d g = config_.gravity_m_s2;
  double gravity_work = 0.0, max_disp2 = 0.0;
  const double power_before = surface_power_w_;
  const std::vector<Eigen::Vector3d>& built_at = state_.neighbors.builtAt();
  const bool track = built_at.size() == n;
  updateActive();
  const std::uint8_t* act = active_.data();
  // First half kick and drift, fused with the displacement check of the neighbour list and the
  // gravity that starts the next force sum. The work of gravity enters the state (the energy put in):
  // it is summed in fixed blocks of particles, and the blocks in order, whatever the thread count.
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double>& gravity_by_block = step_scratch_.gravity_by_block;
  gravity_by_block.assign(blocks, 0.0);
  const ThreadPartition& part = partitionFor(n);
  const Eigen::Vector3d* const x0 = track ? built_at.data() : nullptr;
#pragma omp parallel num_threads(part.parts()) reduction(max : max_disp2) if (part.parts() > 1)
  for (int t = omp_get_thread_num(); t < part.parts(); t += omp_get_num_threads())
    for (std::size_t b = part.blockBegin(t, kBlock); b < std::min(blocks, part.blockBegin(t + 1, kBlock));
         ++b) {
      FirstKickSums sums;
      sums.max_disp2 = max_disp2;
      firstHalfKickAndDrift(p, b * kBlock, std::min(n, (b + 1) * kBlock), act, dt, g, x0, sums);
      gravity_by_block[b] = sums.gravity_work;
      max_disp2 = sums.max_disp2;
    }
  for (double block_work : gravity_by_block) gravity_work += block_work;
  timings_.integrate_s += seconds(t0);
  // The forces, each slab's second half kicks following as soon as its forces are complete.
  SecondKickSums sums;
  computeForces(true, track ? max_disp2 : INFINITY, &sums);
  t0 = std::chrono::steady_clock::now();
  const double ke = sums.ke, v2max = sums.v2max;
  const int bad = sums.bad, escaped = sums.escaped;
  const bool remove_escaped = config_.guards.remove_escaped;
  if (remove_escaped && (escaped > 0 || !too_deep_.empty())) removeEscaped();
  state_.time_s += dt;
  ++state_.step;
  state_.energy_in_j += gravity_work + 0.5 * (power_before + surface_power_w_) * dt;
  timings_.integrate_s += seconds(t0);
  t0 = std::chrono::steady_clock::now();
  const double v_max = config_.guards.max_speed_m_s;
  if (bad > 0 || v2max > v_max * v_max || max_overlap_fraction_ > config_.guards.max_overlap_fraction ||
      max_surface_overlap_fraction_ > config_.guards.max_surface_overlap_fraction ||
      ke > (1.0 + config_.guards.max_energy_gain_fraction) * std::max(state_.energy_in_j, 0.0) + 1e-12)
    checkGuards();  // finds the culprit, restores the checkpoint and throws
  timings_.guard_s += seconds(t0);
  if (state_.step % config_.guards.checkpoint_interval_steps == 0) checkpoint_ = state_;
}

std::size_t DemSystem::removeParticles(const std::vector<std::uint8_t>& drop) {
  const std::size_t n = state_.particles.size();
  if (drop.size() != n)
    throw Error("removeParticles: " + std::to_string(drop.size()) + " flags for " + std::to_string(n) +
                " particles");
  if (!prepared_) prepare();  // validates the particles and sizes their surface history
  std::vector<std::uint8_t> keep(n);
  for (std::size_t i = 0; i < n; ++i) keep[i] = !drop[i];
  rebuildNeighbors(&keep);
  state_.forces_valid = false;  // the forces still hold the removed particles' contacts
  updateActive();
  checkpoint_ = state_;
  return n - state_.particles.size();
}

void DemSystem::removeEscaped() {
  const Particles& p = state_.particles;
  std::vector<std::uint8_t> keep(p.size(), 1);
  for (std::size_t i = 0; i < p.size(); ++i)
    keep[i] = (p.position[i].array() >= config_.domain_lo.array()).all() &&
              (p.position[i].array() <= config_.domain_hi.array()).all();
  for (int i : too_deep_) keep[std::size_t(i)] = 0;
  too_deep_.clear();
  max_surface_overlap_fraction_ = 0.0;  // those past the guard are gone; the others were within it
  const std::size_t before = p.size();
  rebuildNeighbors(&keep);
  removed_count_ += before - state_.particles.size();
  updateActive();
}

void DemSystem::checkGuards() {
  const Particles& p = state_.particles;
  const DemGuardConfig& gc = config_.guards;
  std::ostringstream s;
  s << "DEM at t = " << state_.time_s << " s (step " << state_.step << "): ";
  bool bad = false;
  if (max_overlap_fraction_ > gc.max_overlap_fraction) {
    s << "overlap " << max_overlap_fraction_
      << " of a radius exceeds max_overlap_fraction = " << gc.max_overlap_fraction;
    // Name the pair: where it happens says why (a pinch against a wall, a load the sand cannot carry).
    const NeighborList& nl = state_.neighbors;
    double worst = -1.0;
    std::size_t wi = 0, wj = 0;
    for (std::size_t i = 0; i < p.size() && nl.builtAt().size() == p.size(); ++i)
      for (int k = nl.begin(i); k < nl.begin(i + 1); ++k) {
        const std::size_t j = std::size_t(nl.neighbor(k));
        const double d = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
        const double f = d / std::min(p.radius[i], p.radius[j]);
        if (f > worst) worst = f, wi = i, wj = j;
      }
    if (worst > 0.0)
      s << ", between spheres " << p.id[wi] << " and " << p.id[wj] << " at ("
        << (0.5 * (p.position[wi] + p.position[wj])).transpose() << ") m";
    bad = true;
  }
  if (!bad && max_surface_overlap_fraction_ > gc.max_surface_overlap_fraction) {
    s << "a sphere overlaps a surface by " << max_surface_overlap_fraction_
      << " of its radius, above max_surface_overlap_fraction = " << gc.max_surface_overlap_fraction;
    if (!too_deep_.empty()) {
      const std::size_t i = std::size_t(too_deep_.front());
      s << " (sphere " << p.id[i] << " at (" << p.position[i].transpose() << ") m)";
    }
    s << ": pressed into the surface (a soft surface, a load the sand cannot carry), past its radius it "
         "goes through; guards.remove_escaped removes such spheres instead";
    bad = true;
  }
  double ke = 0.0;
  const double v2max = gc.max_speed_m_s * gc.max_speed_m_s;
  for (std::size_t i = 0; i < p.size() && !bad; ++i) {
    const double v2 = p.velocity[i].squaredNorm();
    if (!std::isfinite(v2) || !p.position[i].allFinite() || !p.angular_velocity[i].allFinite()) {
      s << "particle " << p.id[i] << " has a non-finite state (diverged)";
      bad = true;
    } else if (v2 > v2max) {
      s << "particle " << p.id[i] << " moves at " << std::sqrt(v2)
        << " m/s, above max_speed_m_s = " << gc.max_speed_m_s;
      bad = true;
    } else if ((p.position[i].array() < config_.domain_lo.array()).any() ||
               (p.position[i].array() > config_.domain_hi.array()).any()) {
      s << "particle " << p.id[i] << " left the domain at (" << p.position[i].transpose() << ")";
      bad = true;
    }
    ke += 0.5 * p.mass[i] * v2 + 0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
  }
  // Kinetic energy can only come from the initial motion, gravity and moving surfaces.
  const double budget = std::max(state_.energy_in_j, 0.0);
  if (!bad && ke > (1.0 + gc.max_energy_gain_fraction) * budget + 1e-12) {
    s << "kinetic energy " << ke << " J exceeds the energy put in, " << budget
      << " J, by more than max_energy_gain_fraction = " << gc.max_energy_gain_fraction
      << " (unstable integration: reduce the time step)";
    bad = true;
  }
  if (!bad) return;
  const double t_good = checkpoint_.time_s;
  state_ = checkpoint_;
  pair_live_.clear();
  rest_steps_.clear();
  clearSurfaceLists();  // the checkpoint may be in another particle order
  state_.forces_valid = false;
  s << "; restored the last good state at t = " << t_good << " s";
  throw SimulationError(s.str());
}

double DemSystem::potentialEnergy() const {
  double e = 0.0;
  const Particles& p = state_.particles;
  for (std::size_t i = 0; i < p.size(); ++i) e -= p.mass[i] * config_.gravity_m_s2.dot(p.position[i]);
  return e;
}

double DemSystem::bytesPerParticle() const {
  const std::size_t n = state_.particles.size();
  if (n == 0) return 0.0;
  const double b = double(Particles::bytesPerParticle()) * n + state_.neighbors.bytes() +
                   (state_.pair_shear.capacity() + state_.pair_rolling.capacity()) * sizeof(Eigen::Vector3d) +
                   pair_live_.capacity() + state_.surface_history.bytes();
  double lists = 0.0;
  for (const auto& list : surf_lists_) lists += double(list.bytes());
  lists += double(surf_ref_.capacity() * sizeof(Eigen::Vector3d));
  return (b + lists) / n;
}

}  // namespace core
}  // namespace fedem_terramechanics
