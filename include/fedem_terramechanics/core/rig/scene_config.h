// The scene: every parameter of a run, as plain nested structs with in-class defaults.
// config/hard_terrain.yaml spells out these defaults (a test checks that they agree).
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/contact/contact_params.h"
#include "fedem_terramechanics/core/contact/material.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/terrain/dem_terrain_config.h"
#include "fedem_terramechanics/core/terrain/wong_reece_config.h"

namespace fedem_terramechanics {
namespace core {

/// How the single-wheel test rig moves the carriage.
enum class RigMode {
  kSlip,  ///< angular and linear velocity both imposed (slip-controlled)
  kFree,  ///< angular velocity imposed; the carriage moves under the terrain force against a towing load
};
RigMode rigModeFromName(const std::string& name);  ///< "slip" / "free"; throws Error listing both
const char* rigModeName(RigMode mode);

struct RigConfig {
  RigMode mode = RigMode::kSlip;
  double vertical_load_n = 1295.0;     ///< wheel weight plus external load (the seed's 1295 N) [N]
  double vertical_mass_kg = 0.0;       ///< mass moving vertically; 0 means load / g (dead weight) [kg]
  double carriage_mass_kg = 0.0;       ///< mass moving horizontally in free mode; 0 means vertical mass [kg]
  double towing_load_n = 0.0;          ///< free mode: constant force opposing travel (+x) [N]
  double initial_x_m = 0.0;            ///< start of the wheel centre along the track [m]
  /// The track's lateral place: the wheel centre's y, held (a lane beside a wall, a rover's track) [m]
  double lane_y_m = 0.0;
  double initial_clearance_m = 0.005;  ///< gap between rim and terrain at start [m]
  double approach_speed_m_s = 0.05;    ///< lowering speed until first contact [m/s]
  double load_ramp_time_s = 0.2;       ///< load rises linearly from 0 to its value over this [s]
  double settle_time_s = 0.3;          ///< hold after the ramp before commands are applied [s]
  double settle_damping_rate_per_s = 30.0;   ///< extra vertical damping while settling [1/s]
  double max_angular_velocity_rad_s = 50.0;  ///< commanded wheel speeds beyond are refused [rad/s]
  double max_linear_velocity_m_s = 5.0;      ///< commanded carriage speeds beyond are refused [m/s]
};

struct RigidTerrainConfig {
  double x_start_m = -0.5;  ///< hard-terrain strip extent along x [m]
  double length_m = 6.0;
  double width_m = 0.48;  ///< across y, centred on y = 0 [m]
  double surface_z_m = 0.0;
  int cells_x = 120;  ///< the strip is cells_x * cells_y * 2 triangles
  int cells_y = 4;
  Material material;  ///< seed Table 1 hard terrain: 75 GPa, 0.3, 2400
};

struct TerrainConfig {
  std::string model = "rigid";  ///< one of terrainModelNames()
  RigidTerrainConfig rigid;     ///< the hard-terrain strip (alone for "rigid", before the bin for "dem")
  DemTerrainConfig dem;         ///< the sand bin, used by "dem"
  WongReeceConfig wong_reece;   ///< the semi-empirical soil, used by "wong_reece"
};

struct WheelContactConfig {
  Material material{2.0e6, 0.49, 1800.0};  ///< seed Table 1 wheel
  int contact_slices = 5;                  ///< cylinder wheels: probe spheres across the width
  /// Mesh wheels: probe sphere radius behind each rim vertex [m]; 0: from the mesh (meshProbeRadius with
  /// the rig's load and mesh_probe_overlap_fraction).
  double mesh_probe_radius_m = 0.02;
  double mesh_probe_overlap_fraction = 0.1;  ///< the static overlap a mesh-derived probe radius is sized for
  /// Wheel-hard terrain, seed Table 2: rate damping 50 / 45 1/s, friction 0.3.
  ContactPairParams terrain_contact{0.3, 0.0, DampingModel::kMassProportionalRate, 0.5, 50.0, 45.0};
};

struct IntegratorConfig {
  double time_step_s = 2.0e-4;
  /// A step above this fraction of the terrain's stable step estimate is refused.
  double max_step_fraction = 1.0;
  bool allow_unstable_time_step = false;  ///< explicit override for studies past the limit
};

struct GuardConfig {
  double max_speed_m_s = 20.0;         ///< any body faster than this stops the run [m/s]
  double max_overlap_fraction = 0.25;  ///< contact overlap / radius beyond this stops the run [-]
};

/// Everything the simulation needs. (The ROS node's own settings, frames and rates, are its own:
/// ros/node_config.h.)
struct SceneConfig {
  RigConfig rig;
  TerrainConfig terrain;
  WheelContactConfig wheel;
  IntegratorConfig integrator;
  GuardConfig guards;

  /// Checks every value; all problems are reported at once (throws ConfigError).
  void validate() const;
  /// The same checks, into `report` (nothing thrown).
  void validate(ValidationReport& report) const;
};

/// Names accepted by terrain.model.
std::vector<std::string> terrainModelNames();
/// The same names joined by ", ", for messages and documentation.
std::string terrainModelList();

}  // namespace core
}  // namespace fedem_terramechanics
