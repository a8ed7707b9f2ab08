// DemSystem's force evaluation: the sphere-sphere pairs slab by slab in batches, the sphere-surface
// contacts, the second half kicks that follow them, and the sums the step keeps.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fedem_terramechanics/core/contact/surface_contact.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "seconds_since.h"

namespace fedem_terramechanics {
namespace core {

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
  const NeighborList& nl = st.neighbors;
  Eigen::Vector3d* shear = st.pair_shear.data();
  Eigen::Vector3d* rolling_spring = particle_law_.rollingSpring() ? st.pair_rolling.data() : nullptr;
  const std::vector<std::uint8_t>& slab_all_active = step_scratch_.slab_all_active;
  PairBatch& batch = scratch.batch;
  std::vector<int>& opened = scratch.opened;
  batch.clear();
  // The slab's entries in chunks: gather the touching pairs, forget the opened springs, evaluate
  // and add. Where every sphere of this slab and the next (which holds all their neighbours) is
  // active, no pair needs its flags looked at.
  const std::uint8_t* held =
      slab_all_active[std::size_t(s)] && slab_all_active[std::size_t(s) + 1] ? nullptr : active_.data();
  const int k_end = nl.begin(std::size_t(nl.slabBegin(s + 1)));
  constexpr int kChunk = 256;
  batch.reserve(std::size_t(kChunk + kGatherSlack));
  if (opened.size() < std::size_t(kChunk + kGatherSlack)) opened.resize(std::size_t(kChunk + kGatherSlack));
  for (int k = nl.begin(std::size_t(nl.slabBegin(s))); k < k_end; k += kChunk) {
    const std::size_t n_opened =
        gatherTouchingPairs(nl.owners(), nl.neighbors(), k, std::min(k + kChunk, k_end), st.particles, held,
                            batch, opened.data(), pair_live_.data());
    forgetSprings(opened.data(), n_opened, shear);
    if (rolling_spring) forgetSprings(opened.data(), n_opened, rolling_spring);
    addPairBatch(s, scratch, wake_speed2, contacts, max_overlap);
  }
}

void DemSystem::wakeTouchedSleepers(ThreadScratch& scratch, double wake_speed2) const {
  const Particles& p = state_.particles;
  const std::uint8_t* act = active_.data();
  const PairBatch& batch = scratch.batch;
  for (std::size_t c = 0; c < batch.size; ++c) {
    const int i = batch.i[c], j = batch.j[c];
    if (act[i] == act[j]) continue;
    const int a = act[i] ? i : j;
    const double r2 = p.radius[a] * p.radius[a];
    if (p.velocity[a].squaredNorm() > wake_speed2 || p.angular_velocity[a].squaredNorm() * r2 > wake_speed2)
      scratch.wake.push_back(act[i] ? j : i);
  }
}

void DemSystem::addPairBatch(int s, ThreadScratch& scratch, double wake_speed2, int& contacts,
                             double& max_overlap) {
  DemState& st = state_;
  Particles& p = st.particles;
  const ContactLaw& law = particle_law_;
  const double dt = config_.time_step_s;
  const double e_star = law.e_star_pa;
  const bool measure_elastic = measure_elastic_;
  Eigen::Vector3d* shear = st.pair_shear.data();
  Eigen::Vector3d* rolling_spring = law.rollingSpring() ? st.pair_rolling.data() : nullptr;
  double& elastic = step_scratch_.elastic_by_slab[std::size_t(s)];
  PairBatch& batch = scratch.batch;
  // A sleeping particle touched by a fast awake one wakes at the next step.
  if (wake_speed2 > 0.0) wakeTouchedSleepers(scratch, wake_speed2);
  const bool rolling = law.rolling_friction > 0.0;
  PairBlock& out = scratch.block;
  // (Through local pointers and a local maximum: through the vectors and a reference, each force
  // store, an SSE store that may alias anything, makes the compiler reload them all.)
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
}

// (This and surfaceContactsOfParticle are always inlined into surfacesOfSlab's loop: the compiler
// then fuses and vectorises the contact's arithmetic with its tally as one body, so that a run's bits
// do not depend on how the loop is cut into functions.)
__attribute__((always_inline)) inline void DemSystem::tallySurfaceContact(
    int s, int si, int i, const SurfaceHit& h, const Eigen::Vector3d& force_on_sphere,
    const Eigen::Vector3d& v_surf, double& max_surface_overlap) {
  const Particles& p = state_.particles;
  const DemSurface& surf = surfaces_[si];
  SurfaceTally& t = step_scratch_.tally[std::size_t(s) * surfaces_.size() + std::size_t(si)];
  t.force -= force_on_sphere;
  t.torque -= (h.point - surf.reference_point).cross(force_on_sphere);
  const double along = -force_on_sphere.dot(surf.traction_direction);  // on the surface
  if (along > 0.0)
    t.gross += along;
  else
    t.resistance += along;
  t.power += force_on_sphere.dot(v_surf);  // work the moving surface does on the sand
  ++t.contacts;
  max_surface_overlap = std::max(max_surface_overlap, h.overlap_m / p.radius[i]);
  if (h.overlap_m > config_.guards.max_surface_overlap_fraction * p.radius[i]) t.too_deep.push_back(i);
  if (measure_elastic_)
    step_scratch_.elastic_by_slab[std::size_t(state_.neighbors.slabCount() + s)] +=
        hertzElasticEnergy(surf.law.e_star_pa, p.radius[i], h.overlap_m);
}

__attribute__((always_inline)) inline void DemSystem::surfaceContactsOfParticle(int s, int i,
                                                                                ThreadScratch& scratch,
                                                                                double& max_surface_overlap) {
  DemState& st = state_;
  Particles& p = st.particles;
  const int n_surf = int(surfaces_.size());
  const double dt = config_.time_step_s;
  std::vector<int>& cursor = scratch.cursor;
  std::vector<SurfaceContactState>& current = scratch.current;
  // Whether surface si's list names particle i at its cursor.
  const auto names = [&](int si) {
    return cursor[si] < surf_lists_[si].entryCount() && surf_lists_[si].particle(cursor[si]) == i;
  };
  const bool active = active_[std::size_t(i)] != 0;  // frozen: its contacts and their history stay
  if (active) current.clear();
  // One list naming the particle, one hit, one stored contact (a grain resting on a wall, the usual
  // case): that contact is updated in place.
  int naming = 0;
  for (int si = 0; si < n_surf; ++si) naming += names(si);
  bool updated_in_place = false;
  SurfaceContactState recalled;  // a contact's history, recalled (unless it is updated in place)
  for (int si = 0; si < n_surf; ++si) {
    if (!names(si)) continue;
    const SurfaceNeighborList& list = surf_lists_[si];
    const int e = cursor[si]++;
    if (!active) continue;
    const DemSurface& surf = surfaces_[si];
    std::vector<SurfaceHit>& hits = scratch.hits;
    hits.clear();
    surf.surface->findContactsAmong(p.position[i], p.radius[i], list.triangles(e), list.triangleCount(e),
                                    hits);
    SurfaceContactState* const sole = naming == 1 && hits.size() == 1 ? st.surface_history.sole(i) : nullptr;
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
      p.force[i] += c.law.force_on_j;
      p.torque[i] += rj.cross(c.law.force_on_j);
      if (surf.law.rolling_friction > 0.0) p.torque[i] -= c.rolling_on_surface;
      past.point = h.point;
      past.surface = si;
      if (sole)
        updated_in_place = true;
      else
        current.push_back(past);
      tallySurfaceContact(s, si, i, h, c.law.force_on_j, v_surf, max_surface_overlap);
    }
  }
  if (active && !updated_in_place && (!current.empty() || !st.surface_history.contacts(i).empty()))
    st.surface_history.store(i, current);
}

void DemSystem::surfacesOfSlab(int s, ThreadScratch& scratch, double& max_surface_overlap) {
  DemState& st = state_;
  const NeighborList& nl = st.neighbors;
  const std::uint8_t* act = active_.data();
  const int n_surf = int(surfaces_.size());
  // A cursor into each surface's list (ordered by particle), walked along with i.
  std::vector<int>& cursor = scratch.cursor;
  cursor.resize(surf_lists_.size());
  for (int si = 0; si < n_surf; ++si) cursor[si] = surf_lists_[si].firstEntryFrom(nl.slabBegin(s));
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
          scratch.current.clear();
          st.surface_history.store(k, scratch.current);
        }
      i = stop - 1;
      continue;
    }
    surfaceContactsOfParticle(s, i, scratch, max_surface_overlap);
    next = next_listed();
  }
}

void DemSystem::computeForces(bool initialised, double max_disp2, SecondKickSums* kick) {
  auto t0 = std::chrono::steady_clock::now();
  const int builds = state_.neighbors.builds();
  updateLists(max_disp2);
  timings_.neighbor_s += seconds(t0);
  // After a re-sort, and for positions that have just drifted: a step's spheres are within half the
  // skin of where the list was built at its start and within sqrt(max_disp2) of it now.
  const bool drifted =
      kick && state_.neighbors.builds() == builds && max_disp2 >= 0.0 && std::isfinite(max_disp2);
  updateActive(drifted ? std::sqrt(max_disp2) + 0.5 * config_.skin_m : -1.0);
  t0 = std::chrono::steady_clock::now();
  balanceSlabs();
  if (!initialised) resetForces();
  prepareContactPhases(initialised);
  ContactSums sums;
  contactPhases(kick != nullptr, t0, sums);
  timings_.pair_s += sums.pair_end_s;
  finishContactPhases(kick, sums);
  timings_.surface_s += seconds(t0) - sums.pair_end_s;
  state_.forces_valid = true;
}

void DemSystem::updateLists(double max_disp2) {
  DemState& st = state_;
  const double half_skin = 0.5 * config_.skin_m;
  const bool rebuild = max_disp2 < 0.0 ? st.neighbors.needsRebuild(st.particles)
                                       : (!(max_disp2 <= half_skin * half_skin) ||
                                          st.neighbors.builtAt().size() != st.particles.size());
  if (rebuild) rebuildNeighbors();
  rebuildSurfaceLists();
}

void DemSystem::balanceSlabs() {
  const NeighborList& nl = state_.neighbors;
  const std::size_t n = state_.particles.size();
  const std::uint8_t* act = active_.data();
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
  const bool all_active = active_count_ == n;            // (updateActive's count: no flag to look at)
  const bool counted = resting_.valid(nl.slabStarts());  // (and its count of each slab's)
  for (int s = 0; s < slabs; ++s) {
    const int count = nl.slabBegin(s + 1) - nl.slabBegin(s);
    int active = all_active ? count : counted ? int(resting_.slabActive(s)) : 0;
    for (int i = nl.slabBegin(s); i < nl.slabBegin(s + 1) && !all_active && !counted; ++i) active += act[i];
    slab_active[std::size_t(s)] = active > 0;
    slab_all_active[std::size_t(s)] = active == count;
    const int entries = nl.begin(std::size_t(nl.slabBegin(s + 1))) - nl.begin(std::size_t(nl.slabBegin(s)));
    const double held = resting_.heldThroughout(s) ? 0.0 : 0.2 * (count - active);  // their kicks
    slab_work[std::size_t(s)] = (active > 0 ? entries : 0) + 2.0 * active + held;
  }
  if (slabs > 0)
    partition_.balance(slab_work, nl.slabStarts(), teamSize(n));
  else
    partition_.even(n, teamSize(n));
}

void DemSystem::resetForces() {
  Particles& p = state_.particles;
  const ThreadPartition& part = partition_;
  const Eigen::Vector3d g = config_.gravity_m_s2;
#pragma omp parallel num_threads(part.parts()) if (part.parts() > 1)
  for (int t = omp_get_thread_num(); t < part.parts(); t += omp_get_num_threads())
    for (std::size_t i = part.particleBegin(t); i < part.particleBegin(t + 1); ++i) {
      p.force[i] = p.mass[i] * g;
      p.torque[i].setZero();
    }
}

void DemSystem::prepareContactPhases(bool initialised) {
  DemState& st = state_;
  const int slabs = st.neighbors.slabCount();
  // Sums that enter the state (the energy put in) are kept per slab and added in slab order, so that
  // they, like the trajectories, do not depend on the thread count.
  step_scratch_.elastic_by_slab.assign(2 * std::size_t(std::max(slabs, 0)), 0.0);
  const ContactLaw& law = particle_law_;
  if (law.rollingSpring() && st.pair_rolling.size() != st.pair_shear.size())
    st.pair_rolling.assign(st.pair_shear.size(), Eigen::Vector3d::Zero());  // the law has just got them
  if (!law.rollingSpring()) st.pair_rolling.clear();
  // Which entries may hold a spring: made from the springs whenever the list or the state is new (and
  // on a first evaluation), kept up by the gather between.
  if (!initialised || pair_live_.size() != st.pair_shear.size())
    liveFlagsFromSprings(st.pair_shear, law.rollingSpring() ? &st.pair_rolling : nullptr, pair_live_);
  if (scratch_.size() < std::size_t(omp_get_max_threads())) scratch_.resize(omp_get_max_threads());
  // Surfaces: each particle only writes itself; the surfaces' sums are kept per slab, added in order.
  const int n_surf = int(surfaces_.size());
  step_scratch_.tally.assign(std::size_t(std::max(slabs, 1)) * std::max(n_surf, 1), SurfaceTally{});
  // A particle no surface list names has no surface contacts to forget once they have been looked
  // through for the present lists, unless it was frozen then (a frozen particle keeps its contacts,
  // and may have thawed since: a region moved or cleared, a sleeper woken).
  forget_unlisted_ = forgotten_generation_ != surf_generation_ || frozen_when_forgotten_;
  // What each part's slabs took (their pairs, surfaces and kicks), whoever worked on them, by worker
  // (slab_claims.h): from it the partition learns.
  const ThreadPartition& part = partition_;
  step_scratch_.part_seconds.assign(std::size_t(part.parts()) * std::size_t(part.parts()), 0.0);
  slab_claims_.resize(slabs);
}

void DemSystem::contactPhases(bool kick, std::chrono::steady_clock::time_point t0, ContactSums& sums) {
  Particles& p = state_.particles;
  const NeighborList& nl = state_.neighbors;
  const std::uint8_t* act = active_.data();
  const ThreadPartition& part = partition_;
  const std::vector<std::uint8_t>& slab_active = step_scratch_.slab_active;
  std::vector<double>& part_seconds = step_scratch_.part_seconds;
  const int n_surf = int(surfaces_.size());
  const double wake_speed2 = config_.sleep.enabled && sleeping_count_ > 0
                                 ? config_.sleep.wake_speed_m_s * config_.sleep.wake_speed_m_s
                                 : 0.0;
  const SecondKickContext kc = secondKickContext();
  const std::uint64_t even_token = slab_claims_.newPhase(), odd_token = slab_claims_.newPhase(),
                      surface_token = slab_claims_.newPhase();
  int contacts = 0, bad = 0, escaped = 0;
  double max_overlap = 0.0, max_surface_overlap = 0.0, ke = 0.0, v2max = 0.0, pair_end_s = 0.0;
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
        for (int b : scratch.wake) {
          rest_steps_[std::size_t(b)] = 0;
          resting_.woken(b);
        }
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
        if (kick && !resting_.heldThroughout(s))
          secondHalfKick(p, std::size_t(nl.slabBegin(s)), std::size_t(nl.slabBegin(s + 1)), act, kc, mine);
      });
      ke += mine.ke;
      v2max = std::max(v2max, mine.v2max);
      bad += mine.bad;
      escaped += mine.escaped;
    }
  }
  if (kick && nl.slabCount() <= 0) {  // (no list: no particles)
    SecondKickSums mine;
    secondHalfKick(p, 0, p.size(), act, kc, mine);
    ke += mine.ke, v2max = std::max(v2max, mine.v2max), bad += mine.bad, escaped += mine.escaped;
  }
  sums = ContactSums{contacts, max_overlap, max_surface_overlap, SecondKickSums{ke, v2max, bad, escaped},
                     pair_end_s};
}

void DemSystem::finishContactPhases(SecondKickSums* kick, const ContactSums& sums) {
  const int n_surf = int(surfaces_.size());
  if (n_surf > 0) {
    forgotten_generation_ = surf_generation_;
    frozen_when_forgotten_ = active_count_ < state_.particles.size();
  }
  const std::vector<double>& part_seconds = step_scratch_.part_seconds;
  std::vector<double>& busy = step_scratch_.busy;
  busy.assign(std::size_t(partition_.parts()), 0.0);
  for (std::size_t w = 0; w < busy.size(); ++w)
    for (std::size_t t = 0; t < busy.size(); ++t) busy[t] += part_seconds[w * busy.size() + t];
  partition_.learn(busy);
  if (kick) *kick = sums.kick;
  sumSurfaceTallies();
  pair_contacts_ = sums.contacts;
  if (measure_elastic_) {
    double elastic = 0.0;
    for (double e : step_scratch_.elastic_by_slab) elastic += e;
    state_.energy_in_j += elastic;
  }
  measure_elastic_ = false;
  max_overlap_fraction_ = sums.max_overlap;
  max_surface_overlap_fraction_ = sums.max_surface_overlap;
}

void DemSystem::sumSurfaceTallies() {
  const int n_surf = int(surfaces_.size());
  const int slabs = state_.neighbors.slabCount();
  const std::vector<SurfaceTally>& tally = step_scratch_.tally;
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
}

}  // namespace core
}  // namespace fedem_terramechanics
