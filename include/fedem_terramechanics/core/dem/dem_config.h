// The DEM engine's settings: the sand, its contacts, the step, the guards and sleeping (DemSystem runs
// them; a scene's terrain.dem section holds them).
#pragma once

#include <Eigen/Core>
#include <string>

#include "fedem_terramechanics/core/contact/contact_params.h"
#include "fedem_terramechanics/core/contact/material.h"
#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

struct DemGuardConfig {
  double max_speed_m_s = 20.0;        ///< a particle faster than this stops the run
  double max_overlap_fraction = 0.1;  ///< sphere-sphere overlap / smaller radius beyond this stops the run
  /// Sphere-surface overlap / radius beyond this stops the run: larger, because a soft surface (the
  /// seed's 2 MPa wheel) legitimately takes a grain deep into it.
  double max_surface_overlap_fraction = 0.5;
  double max_energy_gain_fraction = 0.1;  ///< kinetic energy above (1 + f) x energy put in stops the run
  int checkpoint_interval_steps = 1000;   ///< the last good state is at most this many steps old
  /// A particle that leaves the domain is removed (and counted: DemSystem::removedCount) instead of
  /// stopping the run, as LIGGGHTS' "thermo_modify lost ignore". For scenes where the wheel may throw a
  /// grain out of the box the domain allows; a non-finite particle still stops the run. So is a grain
  /// pressed into a surface beyond max_surface_overlap_fraction (pinched by the sand against a soft
  /// wheel: past its radius its centre crosses the surface, the contact turns round and shoots it
  /// through, into the closed wheel).
  bool remove_escaped = false;
};

/// A reduction: particles at rest away from moving surfaces are put to sleep - held still and
/// skipped like frozen ones (DemSystem::setActiveRegion) - and woken by contact. Off by default.
struct DemSleepConfig {
  bool enabled = false;
  /// A particle counts as at rest while its speed and its spin times its radius are below this [m/s].
  double speed_m_s = 0.002;
  /// An awake particle faster than this wakes the sleeping ones it touches [m/s]. Well above
  /// speed_m_s: a woken grain jolts as the contacts it slept in meet its moved neighbours, and with
  /// the two thresholds equal that jolt wakes the next grain, and so on through the whole bed.
  double wake_speed_m_s = 0.02;
  int rest_steps = 2000;  ///< steps in a row at rest before it sleeps
  /// Particles whose rims are within this distance of a moving surface stay awake [m] (the wheel:
  /// the sand it is about to reach is awake before it touches it; wake_zone.h).
  double wake_distance_m = 0.05;

  void validate(const std::string& path, ValidationReport& report) const;
};

struct DemConfig {
  Material particle_material;          ///< the sand (seed Table 1: 75 GPa, 0.3, 2400)
  ContactPairParams particle_contact;  ///< sand-sand
  Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.81};
  double time_step_s = 1e-6;
  double skin_m = 1e-3;                         ///< neighbour-list skin [m]
  Eigen::Vector3d domain_lo{-1.0, -1.0, -1.0};  ///< particles outside stop the run [m]
  Eigen::Vector3d domain_hi{1.0, 1.0, 1.0};
  double rayleigh_fraction = 0.2;  ///< dt <= this x Rayleigh time
  int steps_per_collision = 20;    ///< dt <= Hertz collision time / this
  double impact_speed_m_s = 1.0;   ///< speed at which the Hertz collision time is evaluated
  bool allow_unstable_time_step = false;
  DemGuardConfig guards;
  DemSleepConfig sleep;

  void validate(const std::string& path, ValidationReport& report) const;
};

/// `c` with the settings that tune a run's cost taken out: every sphere awake, and the engine's own
/// neighbour-list skin. Making a scene's bed and the lab's tests on its sand (the bevameter) run so,
/// so that tuning the scene's runs changes neither its bed nor what the lab measures of its sand.
DemConfig withoutRunReductions(DemConfig c);

}  // namespace core
}  // namespace fedem_terramechanics
