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
#include "seconds_since.h"

namespace fedem_terramechanics {
namespace core {

DemConfig withoutRunReductions(DemConfig c) {
  c.sleep.enabled = false;
  c.skin_m = DemConfig{}.skin_m;
  return c;
}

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
  max_radius_m_ = p.size() ? *std::max_element(p.radius.begin(), p.radius.end()) : 0.0;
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
  resting_.invalidate();  // particles may have been added or changed since
  checkpoint_ = state_;
}

void DemSystem::resetEnergyBudget() {
  state_.energy_in_j = state_.particles.kineticEnergy();
  measure_elastic_ = true;  // counted at the next force evaluation
  resting_.invalidate();    // held spheres may have been set moving
}

void DemSystem::setState(DemState s) {
  state_ = std::move(s);
  pair_live_.clear();  // made again from the springs
  const std::size_t n = state_.particles.size();
  if (state_.particles.force.size() != n || state_.particles.torque.size() != n) state_.forces_valid = false;
  clearSurfaceLists();  // they follow the particle order: rebuild them
  rest_steps_.clear();  // a restart wakes everyone
  resting_.invalidate();
  prepared_ = false;
}

void DemSystem::restoreRunCounters(RunCounters c) {
  if (!c.rest_steps.empty() && c.rest_steps.size() != state_.particles.size())
    throw Error("sleep counters for " + std::to_string(c.rest_steps.size()) + " of " +
                std::to_string(state_.particles.size()) + " particles");
  if (!std::isfinite(c.surface_power_w)) throw Error("a surface power that is not finite");
  rest_steps_ = std::move(c.rest_steps);
  resting_.invalidate();
  removed_count_ = c.removed;
  surface_power_w_ = c.surface_power_w;
  measure_elastic_ = c.elastic_pending;
}

void DemSystem::setActiveRegion(const Eigen::AlignedBox3d& box) { setActiveRegions({box}); }

void DemSystem::setActiveRegions(const std::vector<Eigen::AlignedBox3d>& boxes) {
  regions_.clear();
  for (const auto& b : boxes)
    if (!b.isEmpty()) regions_.push_back(b);
}

void DemSystem::clearActiveRegion() { regions_.clear(); }

void DemSystem::setParticleContact(const ContactPairParams& contact) {
  ValidationReport r;
  contact.validate("sand_sand", r);
  r.throwIfAny();
  config_.particle_contact = contact;
  particle_law_ = ContactLaw::make(config_.particle_material, config_.particle_material, contact);
}

int DemSystem::teamSize(std::size_t n) { return n > 4096 ? omp_get_max_threads() : 1; }

void DemSystem::setThreads(int n) {
  if (n > 0) omp_set_num_threads(n);
}

int DemSystem::threads() { return omp_get_max_threads(); }

const ThreadPartition& DemSystem::partitionFor(std::size_t n) {
  const int team = teamSize(n);
  if (partition_.parts() != team || partition_.particleCount() != n) partition_.even(n, team);
  return partition_;
}

void DemSystem::step() {
  // (Particles added since the last step are checked, and get their contact history, there.)
  if (!prepared_ || state_.surface_history.size() != state_.particles.size()) prepare();
  Particles& p = state_.particles;
  const std::size_t n = p.size();
  const double dt = config_.time_step_s;
  if (!state_.forces_valid) computeForces(false, -1.0);
  updateActive();
  resting_.firstKickFlagsTaken();
  moved_particle_steps_ += active_count_;
  auto t0 = std::chrono::steady_clock::now();
  const Eigen::Vector3d g = config_.gravity_m_s2;
  double gravity_work = 0.0, max_disp2 = 0.0;
  const double power_before = surface_power_w_;
  const std::vector<Eigen::Vector3d>& built_at = state_.neighbors.builtAt();
  const bool track = built_at.size() == n;
  const std::uint8_t* act = active_.data();
  // First half kick and drift, fused with the displacement check of the neighbour list and the
  // gravity that starts the next force sum. The work of gravity enters the state (the energy put in):
  // it is summed in fixed blocks of particles, and the blocks in order, whatever the thread count.
  constexpr std::size_t kBlock = 256;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double>& gravity_by_block = step_scratch_.gravity_by_block;
  gravity_by_block.assign(blocks, 0.0);
  // The held spheres at rest: their kick would write what they hold, and add nothing.
  std::vector<SphereRun>& resting = step_scratch_.resting_runs;
  resting_.restingRuns(resting);
  const ThreadPartition& part = partitionFor(n);
  const Eigen::Vector3d* const x0 = track ? built_at.data() : nullptr;
#pragma omp parallel num_threads(part.parts()) reduction(max : max_disp2) if (part.parts() > 1)
  for (int t = omp_get_thread_num(); t < part.parts(); t += omp_get_num_threads())
    for (std::size_t b = part.blockBegin(t, kBlock); b < std::min(blocks, part.blockBegin(t + 1, kBlock));
         ++b) {
      FirstKickSums sums;
      sums.max_disp2 = max_disp2;
      const std::size_t begin = b * kBlock, end = std::min(n, (b + 1) * kBlock);
      const auto after = [](std::size_t i, const SphereRun& r) { return i < r.end; };
      const RestingRuns runs{
          resting.data() + (std::upper_bound(resting.begin(), resting.end(), begin, after) - resting.begin()),
          resting.data() + resting.size()};
      firstHalfKickAndDrift(p, begin, end, act, dt, g, x0, sums, runs);
      gravity_by_block[b] = sums.gravity_work;
      max_disp2 = sums.max_disp2;
    }
  for (double block_work : gravity_by_block) gravity_work += block_work;
  timings_.integrate_s += seconds(t0);
  // The forces, each slab's second half kicks following as soon as its forces are complete.
  SecondKickSums sums;
  computeForces(true, track ? max_disp2 : INFINITY, &sums);
  resting_.forcesDone();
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
  resting_.invalidate();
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
