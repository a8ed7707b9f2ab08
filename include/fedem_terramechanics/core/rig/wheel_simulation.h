// The single-wheel test rig over a terrain: the simulation the node advances.
//
// Degrees of freedom: carriage position x (imposed speed in slip mode, integrated in free mode),
// wheel centre height z (always free, under the constant vertical load), wheel spin angle (imposed
// angular velocity). The wheel centre stays at y = 0. Integration: semi-implicit (symplectic) Euler.
// Start-up, as on real testbeds: the wheel is lowered at approach speed until it touches, then the
// load ramps from 0 to its value with extra vertical damping, holds, and only then are commands applied.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/core/rig/wheel.h"
#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace core {

enum class RigPhase : std::uint8_t { kLowering = 0, kLoading = 1, kDriving = 2 };
const char* rigPhaseName(RigPhase phase);

struct RigCommand {
  double angular_velocity_rad_s = 0.0;  ///< wheel spin about +y [rad/s]
  double linear_velocity_m_s = 0.0;     ///< carriage speed along +x [m/s] (slip mode)
};

/// Full dynamic state of the rig (the terrain keeps its own).
struct RigState {
  std::int64_t step = 0;
  double time_s = 0.0;
  double x_m = 0.0, z_m = 0.0;  ///< wheel centre [m]
  double vx_m_s = 0.0, vz_m_s = 0.0;
  double spin_angle_rad = 0.0, omega_rad_s = 0.0;
  RigPhase phase = RigPhase::kLowering;
  double phase_start_s = 0.0;
  RigCommand command;
};

/// Everything the node publishes about the wheel at one instant.
struct WheelReport {
  double time_s = 0.0;
  RigPhase phase = RigPhase::kLowering;
  double slip = 0.0;
  double omega_rad_s = 0.0, v_m_s = 0.0;
  double drawbar_pull_n = 0.0;     ///< N = G - |R| [N]
  double gross_traction_n = 0.0;   ///< G [N]
  double resistance_n = 0.0;       ///< R (<= 0) [N]
  double normal_force_n = 0.0;     ///< P = sum F_z [N]
  double driving_torque_nm = 0.0;  ///< torque the motor applies about +y = -(terrain torque about +y) [N m]
  double sinkage_m = 0.0;          ///< surface height under the centre - lowest rim point [m]
  int contacts = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< terrain force on the wheel, world [N]
  Eigen::Vector3d torque_nm = Eigen::Vector3d::Zero();  ///< terrain torque about the centre, world [N m]
};

class WheelSimulation {
 public:
  /// Validates the scene and the wheel, checks the time step against the terrain's stability limit
  /// (ConfigError with both figures unless integrator.allow_unstable_time_step), builds the terrain.
  WheelSimulation(const SceneConfig& scene, const WheelGeometry& wheel);
  /// Same, over a terrain built by the caller (scene.terrain.model is then only a label).
  WheelSimulation(const SceneConfig& scene, const WheelGeometry& wheel, std::unique_ptr<Terrain> terrain);
  ~WheelSimulation();

  /// Advances one time step. On divergence throws SimulationError and keeps the last good state.
  void step();
  /// Advances whole steps until the simulated time reaches at least `time_s`.
  void advanceTo(double time_s);

  /// Command applied once the rig is driving; non-finite or out-of-range values throw Error.
  void setCommand(const RigCommand& command);
  void reset();

  const RigState& state() const { return state_; }
  /// Replaces the rig state and its last report (a restart: rig/state_file.h restores the terrain's
  /// own state first); throws Error when the state is not finite.
  void restore(const RigState& state, const WheelReport& report);
  const WheelReport& report() const { return report_; }
  const SceneConfig& scene() const { return scene_; }
  const WheelGeometry& wheel() const { return wheel_; }
  Terrain& terrain() { return *terrain_; }
  const Terrain& terrain() const { return *terrain_; }
  double timeStep() const { return scene_.integrator.time_step_s; }
  /// Largest step the stability limit allows for this scene [s].
  double stableTimeStep() const { return stable_dt_; }
  double verticalMass() const { return vertical_mass_kg_; }
  /// A mesh wheel's probe radius as the terrain made here uses it (resolvedProbeRadius, worked out once);
  /// for a terrain handed in, the scene's wheel.mesh_probe_radius_m.
  double meshProbeRadius() const { return probe_radius_m_; }
  /// Kinetic energy of rig and terrain [J].
  double kineticEnergy() const;
  /// Terrain particles removed for leaving the domain (see Terrain::removedParticles).
  std::size_t removedParticles() const { return terrain_->removedParticles(); }
  WheelKinematics kinematics() const { return kinematicsOf(state_); }

 private:
  void init();
  WheelKinematics kinematicsOf(const RigState& s) const;
  void check(const RigState& next, const TerrainForces& f) const;
  void updateReport(const TerrainForces& f);

  SceneConfig scene_;
  WheelGeometry wheel_;
  std::unique_ptr<Terrain> terrain_;
  RigState state_;
  WheelReport report_;
  double vertical_mass_kg_ = 0.0;
  double carriage_mass_kg_ = 0.0;
  double stable_dt_ = 0.0;
  double probe_radius_m_ = 0.0;
};

}  // namespace core
}  // namespace fedem_terramechanics
