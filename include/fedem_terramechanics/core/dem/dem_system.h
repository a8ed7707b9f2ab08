// The discrete-element system: sand spheres, their contacts with each other and with FE surfaces,
// integrated with velocity Verlet (translation and rotation) under gravity.
//
// Contact detection (neighbor_list.h): particles are re-sorted in cell order at every neighbour-list
// rebuild (x the slowest cell index), so memory follows space. The pair loop runs in two phases over
// x-slabs of cells, even slabs then odd slabs: a pair (i < j) touches only slab(i) and slab(i) + 1, so
// slabs of one parity never write the same particle. Each slab is processed in a fixed order and the
// slab decomposition does not depend on the thread count: results are bit-identical for any number of
// OpenMP threads. Each thread works on a contiguous run of slabs, balanced by their work, in every loop
// of a step (thread_partition.h), so that the particles' data stays in its core's cache.
//
// Contact history: the Mindlin spring of a particle pair lives beside the neighbour list and is carried
// across rebuilds and re-sorting by particle identity; a particle's surface contacts keep theirs per
// particle, matched by contact point.
//
// Stability: the time step is checked against the Rayleigh time and the Hertz collision time before the
// first step (ConfigError with both figures unless allow_unstable_time_step). Every step is guarded
// (non-finite values, speed, overlap, domain, kinetic energy above the energy put in); a tripped guard
// restores the last checkpoint (taken every checkpoint_interval_steps) and throws SimulationError.
#pragma once

#include <Eigen/Geometry>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"
#include "fedem_terramechanics/core/dem/dem_config.h"
#include "fedem_terramechanics/core/dem/half_kicks.h"
#include "fedem_terramechanics/core/dem/neighbor_list.h"
#include "fedem_terramechanics/core/dem/pair_batch.h"
#include "fedem_terramechanics/core/dem/particles.h"
#include "fedem_terramechanics/core/dem/resting_slabs.h"
#include "fedem_terramechanics/core/dem/slab_claims.h"
#include "fedem_terramechanics/core/dem/surface_history.h"
#include "fedem_terramechanics/core/dem/surface_neighbor_list.h"
#include "fedem_terramechanics/core/dem/thread_partition.h"
#include "fedem_terramechanics/core/dem/wake_zone.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/geometry/mesh_surface.h"

namespace fedem_terramechanics {
namespace core {

/// Stability figures of a particle set with these materials.
struct DemTimeScales {
  double rayleigh_s = 0.0;       ///< t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), smallest radius
  double hertz_s = 0.0;          ///< t_H = 2.87 (m*^2 / (R* E*^2 v))^(1/5), two smallest spheres
  double max_time_step_s = 0.0;  ///< min(rayleigh_fraction t_R, t_H / steps_per_collision): enforced
  /// The largest stable step for the spin of the smallest sphere held by a dozen like spheres at up to
  /// the overlap guard's depth (core/contact/spin_mode.h). Reported and warned about, not enforced: it is the
  /// worst case of a dense force chain, which a loose frictional bed seldom forms (DemSystem::setUpWarnings).
  double spin_mode_s = 0.0;
};

/// A surface in the DEM and what the particles did to it this step (world frame).
struct DemSurface {
  std::shared_ptr<MeshSurface> surface;
  ContactLaw law;                                             ///< particle-surface law
  Eigen::Vector3d reference_point = Eigen::Vector3d::Zero();  ///< torque reference [m]
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();          ///< force of the particles on it [N]
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();        ///< about reference_point [N m]
  /// G and R: the sums of the positive and of the negative components of its contact forces along
  /// traction_direction (a unit vector; +x unless its owner sets it, e.g. to a wheel's heading) [N].
  double gross_traction_n = 0.0;
  double resistance_n = 0.0;
  Eigen::Vector3d traction_direction = Eigen::Vector3d::UnitX();
  int contacts = 0;
};

/// Everything that evolves (a checkpoint is a copy of it).
struct DemState {
  Particles particles;
  NeighborList neighbors{1e-3};
  std::vector<Eigen::Vector3d> pair_shear;  ///< aligned with the neighbour list
  /// Elastic-plastic rolling springs [N m], aligned with the neighbour list; empty unless the
  /// sand-sand law has them.
  std::vector<Eigen::Vector3d> pair_rolling;
  SurfaceHistory surface_history;
  double time_s = 0.0;
  std::int64_t step = 0;
  double energy_in_j = 0.0;  ///< initial kinetic energy + work of gravity and of moving surfaces
  /// particles.force / torque hold the forces at the present positions (velocity Verlet's carried
  /// half of the step); a restart that keeps them continues bit for bit.
  bool forces_valid = false;
};

/// Time spent in the parts of a step [s, wall]. surface_s holds the sphere-surface contacts and the
/// second half kick (one pass per slab: its particles are kicked once their forces are complete); integrate_s
/// the first half kick and drift; active_s the active flags (the region's and the sleep counters').
struct DemTimings {
  double neighbor_s = 0.0, pair_s = 0.0, surface_s = 0.0, integrate_s = 0.0, guard_s = 0.0, active_s = 0.0;
};

class DemSystem {
 public:
  explicit DemSystem(const DemConfig& config);

  /// Velocities changed here between steps are to be followed by resetEnergyBudget(): the energy
  /// guard needs it, and the next step then looks at every particle again (resting_slabs.h).
  Particles& particles() { return state_.particles; }
  const Particles& particles() const { return state_.particles; }
  /// The sphere-sphere contact law built from the configuration.
  const ContactLaw& particleLaw() const { return particle_law_; }
  /// Adds a surface of `material` touching the sand with `contact`; returns its index.
  int addSurface(std::shared_ptr<MeshSurface> surface, const Material& material,
                 const ContactPairParams& contact,
                 const Eigen::Vector3d& reference_point = Eigen::Vector3d::Zero());
  DemSurface& surface(int i) { return surfaces_[i]; }
  const DemSurface& surface(int i) const { return surfaces_[i]; }
  int surfaceCount() const { return int(surfaces_.size()); }

  DemTimeScales timeScales() const;
  /// What the set-up check allows but the engine's own analysis doubts (a step above the force-chain
  /// spin limit), one message each; empty when there is nothing to say.
  std::vector<std::string> setUpWarnings() const;
  /// Checks the particles and the time step; the first step() calls it. Throws ConfigError.
  void prepare();
  /// One velocity-Verlet step; throws SimulationError after restoring the last checkpoint.
  void step();

  double time() const { return state_.time_s; }
  std::int64_t stepCount() const { return state_.step; }
  const NeighborList& neighbors() const { return state_.neighbors; }
  int pairContacts() const { return pair_contacts_; }
  /// Particles removed for leaving the domain or being pressed through a surface
  /// (guards.remove_escaped), since construction.
  std::size_t removedCount() const { return removed_count_; }
  const DemTimings& timings() const { return timings_; }
  /// The threads the engine's steps use from the next one on (the process's OpenMP setting; 0 or less
  /// leaves it). The trajectories do not depend on it.
  static void setThreads(int n);
  static int threads();
  /// The particles each step has moved (active ones), summed over the steps since construction: the
  /// work a run has cost in the field's unit, whatever the machine.
  std::uint64_t movedParticleSteps() const { return moved_particle_steps_; }
  const DemConfig& config() const { return config_; }
  const DemState& state() const { return state_; }
  /// Surface si's contact list (for tests).
  const SurfaceNeighborList& surfaceList(int si) const { return surf_lists_[std::size_t(si)]; }
  /// Velocities were changed from outside (a kick, an imposed motion): the energy put in restarts from
  /// the present kinetic and elastic energy, so that the energy guard does not take it for instability.
  void resetEnergyBudget();
  /// Removes the particles with drop[i] != 0 (the grains a tool set into the bed displaces), keeping
  /// every other particle's contact history; they are not counted in removedCount(), and a later
  /// restore of the last good state does not bring them back. Returns how many were removed; throws
  /// Error when drop does not have one flag per particle.
  std::size_t removeParticles(const std::vector<std::uint8_t>& drop);
  /// Replaces the evolving state (a restart); the next step re-validates it. Every particle wakes.
  void setState(DemState state);
  /// What evolves besides the state and a checkpoint needs with it for the run to continue bit for bit.
  struct RunCounters {
    /// Steps each particle has been at rest, in particle order (empty while sleeping is off).
    std::vector<std::uint32_t> rest_steps;
    std::size_t removed = 0;
    double surface_power_w = 0.0;  ///< at the last force evaluation (the energy guard's half step)
    bool elastic_pending = false;  ///< the energy budget still to take in the elastic energy
  };
  RunCounters runCounters() const {
    return {rest_steps_, removed_count_, surface_power_w_, measure_elastic_};
  }
  /// After setState: the counters of the run being continued. Throws Error when the sleep counters
  /// are not one per particle (or none).
  void restoreRunCounters(RunCounters counters);
  double potentialEnergy() const;
  /// Bytes held per particle by the particle arrays, the neighbour list and the contact history.
  double bytesPerParticle() const;

  /// The active region (a reduction): from the next step on, particles whose centre lies outside `box`
  /// are frozen - held still, skipped by the integrator and by the sphere-surface loop, their mutual
  /// contacts not evaluated - while active particles still feel them as fixed neighbours. Their contact
  /// history is kept, so a particle that re-enters the region carries on. An empty (default) box
  /// region means every particle is active.
  void setActiveRegion(const Eigen::AlignedBox3d& box);
  /// The active region as the union of `boxes` (each body's region, for several bodies in one bed):
  /// a particle is active inside any of them. The empty boxes are left out; none left: every particle
  /// is active.
  void setActiveRegions(const std::vector<Eigen::AlignedBox3d>& boxes);
  void clearActiveRegion();
  /// Replaces the sand-sand contact parameters from the next step on (e.g. frictionless packing, then
  /// the sand's own friction). Throws ConfigError for invalid parameters.
  void setParticleContact(const ContactPairParams& contact);
  /// Active particles at the last step (all of them without a region or sleeping).
  std::size_t activeCount() const { return active_count_; }
  /// Particles asleep at the last step (DemConfig::sleep).
  std::size_t sleepingCount() const { return sleeping_count_; }
  /// Whether the active flags and the half kicks pass over the slabs where no flag and no sphere can
  /// change (resting_slabs.h; on by default). Off, every sphere is looked at in every step: the same
  /// results, for tests and measurements.
  void setSkipRestingSlabs(bool on) { skip_resting_ = on; }

 private:
  /// Re-sorts the particles in cell order and rebuilds the neighbour list, keeping contact history;
  /// particles with keep[i] == 0 (when given) are dropped on the way.
  void rebuildNeighbors(const std::vector<std::uint8_t>* keep = nullptr);
  /// Rebuilds the surface lists that are invalid or whose surface moved more than half the skin.
  void rebuildSurfaceLists();
  /// After a re-sort (new k = old order[k] of n_old particles): every surface list again, the fixed
  /// surfaces' entries carried over for the particles that have not moved.
  void resortSurfaceLists(const std::vector<int>& order, std::size_t n_old);
  void clearSurfaceLists();
  /// Forces at the present positions. `initialised`: force and torque already hold gravity and zero;
  /// `max_disp2`: the largest squared displacement since the list was built (< 0: compute it here).
  /// With `kick`, each slab's second half kicks (half_kicks.h) follow its surface contacts (once its
  /// forces are complete, while its data are in cache), and the guards' scan's sums are left in *kick.
  void computeForces(bool initialised, double max_disp2, SecondKickSums* kick = nullptr);
  // computeForces' steps, in order. The lists: the pair list rebuilt when a sphere has moved half the
  // skin since it was built (`max_disp2`, < 0: measured here), the surface lists, the active flags.
  void updateLists(double max_disp2);
  // Which slabs hold active spheres, and the threads' shares of the slabs by their work.
  void balanceSlabs();
  // Gravity on every sphere, no torque.
  void resetForces();
  // The per-step sums and flags sized and cleared, the springs' flags made where they must be.
  void prepareContactPhases(bool initialised);
  // What the contact phases sum over the team.
  struct ContactSums {
    int contacts = 0;
    double max_overlap = 0.0, max_surface_overlap = 0.0;
    SecondKickSums kick;
    double pair_end_s = 0.0;  // when the pairs were done, since `t0` [s]
  };
  // The team's phases: the pairs of the even slabs, of the odd ones, then each slab's surface
  // contacts and (with `kick`) second half kicks.
  void contactPhases(bool kick, std::chrono::steady_clock::time_point t0, ContactSums& sums);
  // The partition learns from the phases' times; the sums go to the surfaces and the state.
  void finishContactPhases(SecondKickSums* kick, const ContactSums& sums);
  // Each surface's force, torque, traction, contacts and power, summed over the slabs in order.
  void sumSurfaceTallies();
  /// What the second half kick needs, read from the configuration once per step.
  SecondKickContext secondKickContext();
  void checkGuards();
  /// Drops the particles outside the domain and those pressed into a surface past the guard
  /// (guards.remove_escaped), keeping everyone else's history.
  void removeEscaped();

  DemConfig config_;
  ContactLaw particle_law_;
  DemState state_;
  DemState checkpoint_;
  std::vector<DemSurface> surfaces_;
  bool prepared_ = false;
  bool measure_elastic_ = true;
  int pair_contacts_ = 0;
  double max_overlap_fraction_ = 0.0;  // sphere-sphere, last force evaluation
  std::size_t removed_count_ = 0;
  double max_surface_overlap_fraction_ = 0.0;  // sphere-surface
  std::vector<int> too_deep_;                  // spheres past max_surface_overlap_fraction, last evaluation
  double surface_power_w_ = 0.0;
  // Surface neighbour lists, one per surface: all rebuilt with the pair list (a re-sort), and one alone
  // when its surface has moved more than half the skin.
  std::vector<SurfaceNeighborList> surf_lists_;
  // Where each particle's entries of the synced lists were made (particle order), and which lists hold
  // only entries made there (the others are made afresh at every re-sort).
  std::vector<Eigen::Vector3d> surf_ref_;
  std::vector<std::uint8_t> surf_synced_;
  // Counts the changes to the surface lists; the surface loop forgets the ended contacts of the
  // particles no list names only when the lists have changed since it last did
  // (forgotten_generation_) or some particle was frozen then (and kept its contacts).
  std::uint64_t surf_generation_ = 0, forgotten_generation_ = ~std::uint64_t(0);
  bool frozen_when_forgotten_ = false, forget_unlisted_ = true;
  // Each thread's scratch, kept from step to step: the pair loop's (touching pairs, list entries whose
  // contact opened, sleeping particles to wake) and the surface loop's (hits, contacts, list cursors).
  struct ThreadScratch {
    PairBatch batch;
    PairBlock block;  // the law's inputs and results for a block of the batch
    std::vector<int> opened;
    std::vector<int> wake;  // sleeping particles touched by a fast awake one this step
    std::vector<SurfaceHit> hits;
    std::vector<SurfaceContactState> current;
    std::vector<int> cursor;
  };
  std::vector<ThreadScratch> scratch_;
  // Per entry of the neighbour list: 1 where its springs may be non-zero (gatherTouchingPairs keeps
  // it); empty when it must be made again from the springs (a new list or state).
  std::vector<std::uint8_t> pair_live_;
  // What one x-slab of particles did to one surface (summed in slab order: deterministic).
  struct SurfaceTally {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
    double gross = 0.0, resistance = 0.0, power = 0.0;
    int contacts = 0;
    std::vector<int> too_deep;  // particles pressed into the surface past the guard
  };
  // Per-step sums and flags by slab / block, kept so that a step allocates nothing.
  struct StepScratch {
    std::vector<std::uint8_t> slab_active, slab_all_active;
    std::vector<SphereRun> resting_runs;  // the first kick's (RestingSlabs::restingRuns)
    std::vector<int> flag_chunks;         // the chunks whose active flags are evaluated (resting_slabs.h)
    std::vector<double> slab_work, elastic_by_slab, gravity_by_block, busy, part_seconds;
    std::vector<SurfaceTally> tally;  // slab-major, one per surface
  };
  StepScratch step_scratch_;
  // The sphere-sphere contacts of slab s's list entries (its spheres with those of this slab and the
  // next): gathered, evaluated and their forces added in list order. Adds to the count of touching
  // pairs, the largest overlap and the slab's elastic energy; a sleeping sphere touched by a sphere
  // faster than wake_speed2^(1/2) goes on the scratch's list to wake.
  void pairsOfSlab(int s, ThreadScratch& scratch, double wake_speed2, int& contacts, double& max_overlap);
  // The scratch's batch of slab s's touching pairs: evaluated, their forces and torques added in list
  // order, the sleepers they touch noted; then emptied.
  void addPairBatch(int s, ThreadScratch& scratch, double wake_speed2, int& contacts, double& max_overlap);
  // The batch's sleeping spheres touched by an awake one faster than wake_speed2^(1/2), onto the
  // scratch's list to wake.
  void wakeTouchedSleepers(ThreadScratch& scratch, double wake_speed2) const;
  // The sphere-surface contacts of slab s's particles (their forces from the other spheres complete;
  // the slab has active spheres and there are surfaces). Adds to the slab's surface tallies and
  // elastic energy and to the largest surface overlap.
  void surfacesOfSlab(int s, ThreadScratch& scratch, double& max_surface_overlap);
  // Particle i's contacts with the surfaces whose lists name it at the scratch's cursors (which it
  // moves on past it): their forces, history and tallies.
  void surfaceContactsOfParticle(int s, int i, ThreadScratch& scratch, double& max_surface_overlap);
  // One contact of particle i (slab s) with surface si into the slab's tally of that surface, the
  // largest overlap and the slab's elastic energy.
  void tallySurfaceContact(int s, int si, int i, const SurfaceHit& h, const Eigen::Vector3d& force_on_sphere,
                           const Eigen::Vector3d& v_surf, double& max_surface_overlap);
  DemTimings timings_;
  std::uint64_t moved_particle_steps_ = 0;
  // Active region: flags in particle order (recomputed after every re-sort), 1 = active.
  std::vector<Eigen::AlignedBox3d> regions_;  // the active region's boxes (none: no region)
  std::vector<std::uint8_t> active_;
  std::size_t active_count_ = 0;
  // Sleeping: steps each particle has been at rest (in particle order, re-sorted with the particles;
  // not in the state: a restart wakes everyone).
  std::vector<std::uint32_t> rest_steps_;
  std::size_t sleeping_count_ = 0;
  double max_radius_m_ = 0.0;  // the largest sphere's, at prepare() (removals only lower it)
  // The flags; `drift` >= 0: only the spheres have moved since the last flags, by at most that.
  void updateActive(double drift = -1.0);
  void markActive(double drift);  // updateActive's work, untimed
  // What decides a sphere's flag: the region, a union of boxes within [lo, hi] (one infinite box
  // without a region), and, with sleeping, the moving surfaces' wake zones (each: its world box, the
  // zone, the world-to-body transform) and the steps at rest after which a sphere sleeps.
  struct ActiveRule {
    Eigen::Vector3d lo, hi;                    // the bounds of the region
    std::vector<Eigen::AlignedBox3d> regions;  // the region, their union (one infinite box without)
    std::vector<Eigen::AlignedBox3d> moving;
    std::vector<const WakeZone*> zones;
    std::vector<Eigen::Isometry3d> to_body;
    std::uint32_t asleep_after = 0;
  };
  ActiveRule activeRule() const;
  // Per surface, its wake zone (wake_zone.h) at the reach sleeping needs now, made when the reach or
  // the surfaces have changed.
  std::vector<WakeZone> wake_zones_;
  void updateWakeZones();
  // The flags of spheres [begin, end) (a chunk of resting_slabs.h; a sleep counter is reset inside a
  // wake zone), and what they are.
  RestingSlabs::Record markChunk(const ActiveRule& rule, std::size_t begin, std::size_t end);
  // Every sphere's flag, without the slabs' records (no neighbour list to say which are which).
  void markEveryActive(const ActiveRule& rule);
  RestingSlabs resting_;
  bool skip_resting_ = true;
  // The threads' shares of the particles (thread_partition.h): balanced by slab work at every force
  // evaluation; partitionFor() splits evenly when the particles or the thread count have changed since.
  ThreadPartition partition_;
  SlabClaims slab_claims_;  // who works on which slab, phase by phase
  static int teamSize(std::size_t n);
  const ThreadPartition& partitionFor(std::size_t n);
};

}  // namespace core
}  // namespace fedem_terramechanics
