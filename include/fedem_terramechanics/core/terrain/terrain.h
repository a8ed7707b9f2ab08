// The terrain interface: every model (rigid, Wong-Reece, DEM) answers the same questions.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/state_container.h"

namespace fedem_terramechanics {
namespace core {

/// Motion of the wheel frame (see wheel.h), world coordinates.
struct WheelKinematics {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();   ///< of the wheel centre [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

/// What the terrain does to one wheel over one step, world frame.
struct TerrainForces {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< total force on the wheel [N]
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();  ///< about the wheel centre [N m]
  /// G and R: the sums of the contact forces' positive and negative components along the wheel's
  /// heading (wheelHeading: +x for the rig's wheel) [N].
  double gross_traction_n = 0.0;
  double resistance_n = 0.0;  ///< (<= 0)
  int contacts = 0;
  double max_overlap_fraction = 0.0;  ///< largest overlap / radius among the wheel's contacts [-]
  double sinkage_m = 0.0;             ///< at the step's start (wheelSinkage) [m]
};

/// The height of the lowest point of the rim of a wheel of radius r at `wheel`: r below the centre for a
/// level axle [m].
double lowestRimZ(double radius_m, const WheelKinematics& wheel);
/// A wheel of radius r's sinkage at `wheel`, on ground whose undisturbed surface under its centre is at
/// `surface_z_m`: that height less the rim's lowest point [m]; 0 where there is no ground (a NaN
/// height).
double wheelSinkage(double surface_z_m, double radius_m, const WheelKinematics& wheel);
/// Adds to `out` the means over `steps` steps of the force, torque, G and R summed in `sum`.
void addMean(TerrainForces& out, const TerrainForces& sum, int steps);

/// One point of the terrain's visual cloud (a particle, or a vertex of a surface).
struct TerrainPoint {
  Eigen::Vector3f position_m;
  float radius_m;
  Eigen::Vector3f velocity_m_s;
  std::uint32_t id = 0;  ///< a particle's stable id (follow it from cloud to cloud); 0 for surface points
};

/// What a terrain's steps have cost since it was made (sums): the particle-steps moved and the wall
/// time by part of a particle engine's step (zero for the continuum models, whose steps cost little).
struct TerrainCost {
  double particle_steps = 0.0;  ///< over the steps, the particles each moved
  double lists_s = 0.0;         ///< neighbour and surface lists: rebuilds, re-sorts [s]
  double active_s = 0.0;        ///< which particles move: the active region and sleeping [s]
  double pairs_s = 0.0;         ///< particle-particle contacts [s]
  double surfaces_s = 0.0;      ///< particle-surface contacts and the second half kick [s]
  double integrate_s = 0.0;     ///< first half kick and drift [s]
  double guards_s = 0.0;        ///< the divergence guards and checkpoints [s]
};

/// A terrain carries one or more bodies (wheels), fixed when it is made, numbered in the order it was
/// made with; each step takes every body's kinematics and answers every body's forces.
class Terrain {
 public:
  virtual ~Terrain() = default;
  virtual std::string modelName() const = 0;
  /// The bodies the terrain carries.
  virtual std::size_t bodyCount() const = 0;
  /// The forces on each body at its current kinematics (`bodies[k]` for body k) into `forces` (one per
  /// body); advances the terrain's own state by dt. Throws Error when `bodies` does not hold one
  /// kinematics per body.
  virtual void step(const std::vector<WheelKinematics>& bodies, double dt_s,
                    std::vector<TerrainForces>& forces) = 0;
  /// The one-body case: the forces on a terrain's only body (Error on a terrain of several).
  TerrainForces step(const WheelKinematics& wheel, double dt_s);
  /// Height of the undisturbed surface at (x, y) [m]: the sinkage datum. NaN where there is no terrain.
  virtual double surfaceHeight(double x_m, double y_m) const = 0;
  /// Top of anything under the box [x - hx, x + hx] x [y - hy, y + hy] (where a wheel may be lowered
  /// from without touching) [m]; the undisturbed surface by default.
  virtual double highestPointUnder(double x_m, double y_m, double hx_m, double hy_m) const {
    (void)hx_m;
    (void)hy_m;
    return surfaceHeight(x_m, y_m);
  }
  /// Largest stable time step for this terrain with body k under `vertical_loads_n[k]` (each moving the
  /// vertical mass it was made with) [s]. Throws Error when there is not one load per body.
  virtual double stableTimeStep(const std::vector<double>& vertical_loads_n) const = 0;
  /// Largest period over which a vehicle coupled to the terrain may hold its bodies' motion (their
  /// contacts' stability; the terrain's own steps inside the period are its stable step's business)
  /// [s]. The stable step itself for terrains without dynamics of their own.
  virtual double couplingTimeStep(const std::vector<double>& vertical_loads_n) const {
    return stableTimeStep(vertical_loads_n);
  }
  /// Kinetic energy of the terrain's own bodies [J] (0 for rigid models).
  virtual double kineticEnergy() const { return 0.0; }
  /// What the terrain's set-up allowed but doubts (e.g. a DEM step above the force-chain spin limit),
  /// for the node to log; empty when there is nothing to say.
  virtual std::vector<std::string> setUpWarnings() const { return {}; }
  /// Particles the terrain models (DEM spheres; 0 for continuum models).
  virtual std::size_t particleCount() const { return 0; }
  /// Of those, the ones that moved at the last step (not frozen outside an active region, not asleep).
  virtual std::size_t movingParticles() const { return particleCount(); }
  /// Of those, the ones asleep at the last step.
  virtual std::size_t sleepingParticles() const { return 0; }
  /// Particles the terrain has removed for leaving its domain (DEM, guards.remove_escaped).
  virtual std::size_t removedParticles() const { return 0; }
  /// True where (x, y) is over deformable ground (the sand bin, the soil), false over hard ground.
  virtual bool softGroundAt(double x_m, double y_m) const {
    (void)x_m;
    (void)y_m;
    return false;
  }
  /// The cost of the steps taken since the terrain was made.
  virtual TerrainCost cost() const { return {}; }
  /// Appends the points that show the terrain (particles, or surface vertices for rigid models).
  virtual void samplePoints(std::vector<TerrainPoint>& out) const = 0;
  /// Forgets contact history and returns to the initial state.
  virtual void reset() = 0;
  /// Writes what of the terrain evolves (contact springs, ruts, the DEM's sand and its counters): the
  /// terrain's part of a checkpoint.
  virtual void saveState(ByteWriter& w) const = 0;
  /// Reads what saveState wrote, into a terrain built from the same scene; the run then continues
  /// bit for bit. Throws Error on contents that do not fit this terrain.
  virtual void restoreState(ByteReader& r) = 0;

 protected:
  /// Throws Error naming the model unless `given` (kinematics or loads) is one per body.
  void checkBodyCount(std::size_t given, const char* what) const;
};

}  // namespace core
}  // namespace fedem_terramechanics
