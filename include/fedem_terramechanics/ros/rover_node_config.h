// The rover node's own settings (the scene file's `rover_node` section, or ~rover_node/...
// parameters): frames, rates, clock mode. The rover's are vehicle::RoverConfig (`rover`), the
// terrain's the scene's.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/io/schema.h"
#include "fedem_terramechanics/vehicle/rover_config.h"

namespace fedem_terramechanics {

struct RoverNodeConfig {
  std::string odom_frame = "odom";  ///< the fixed frame of odometry, tf and the cloud (REP 105)
  /// Put before the rover's frames (its URDF links): "a/" for a second rover beside the first.
  std::string frame_prefix;
  double publish_rate_hz = 100.0;     ///< odom, tf, joint_states, rover_state [Hz, sim time]
  double cloud_rate_hz = 5.0;         ///< terrain PointCloud2, built only when subscribed [Hz]
  int cloud_stride = 1;               ///< keep every n-th terrain point in the cloud
  double diagnostics_rate_hz = 1.0;   ///< /diagnostics [Hz, wall time]
  double real_time_factor_cap = 0.0;  ///< 0: as fast as possible; else sim/wall speed limit
  bool lock_step = false;             ///< advance one control period per received RoverCommand
  double control_period_s = 0.01;     ///< lock-step period [s]
  /// Lock-step: no command for this long ends the run, exit 3. 0: wait for ever [s, wall time].
  double lock_step_timeout_s = 0.0;
  /// Free-running: the wheels stop when no command has come for this long (0: the last is held) [s, sim].
  double command_timeout_s = 0.0;
  double end_time_s = 0.0;  ///< 0: run until shut down; else stop (exit 0) at this sim time
  int threads = 0;          ///< threads of the terrain's engine (0: OpenMP's choice)
  /// Empty: the rover drives on the scene's terrain, in this node. Else the full name of a terrain_node
  /// (e.g. /terrain/fedem_terrain) whose terrain it drives on, across the co-simulation interface
  /// (docs/cosim.md): that node carries the rover's wheel links, and this node's terrain section is
  /// not used (its guards and limits are).
  std::string terrain_node;
  /// How long to wait for that node to load its terrain, and for each of its answers [s, wall time].
  double terrain_timeout_s = 60.0;

  /// Checks every value into `report` (paths "rover_node.<key>").
  void validate(core::ValidationReport& report) const;
};

template <class V>
void visitRoverNodeConfig(V& v, RoverNodeConfig& c) {
  v.field("odom_frame", c.odom_frame);
  v.field("frame_prefix", c.frame_prefix);
  v.field("publish_rate_hz", c.publish_rate_hz);
  v.field("cloud_rate_hz", c.cloud_rate_hz);
  v.field("cloud_stride", c.cloud_stride);
  v.field("diagnostics_rate_hz", c.diagnostics_rate_hz);
  v.field("real_time_factor_cap", c.real_time_factor_cap);
  v.field("lock_step", c.lock_step);
  v.field("control_period_s", c.control_period_s);
  v.field("lock_step_timeout_s", c.lock_step_timeout_s);
  v.field("command_timeout_s", c.command_timeout_s);
  v.field("end_time_s", c.end_time_s);
  v.field("threads", c.threads);
  v.field("terrain_node", c.terrain_node);
  v.field("terrain_timeout_s", c.terrain_timeout_s);
}

/// What the rover node runs: its own settings, the rover's and the scene's.
struct RoverNodeScene {
  RoverNodeConfig node;
  vehicle::RoverConfig rover;
  core::SceneConfig scene;
};

/// Reads and validates the three from one YAML map; every problem reported at once, prefixed with
/// `source`, in one core::ConfigError.
RoverNodeScene roverNodeSceneFromYaml(const YAML::Node& root, const std::string& source);
/// The keys of the `rover_node` and `rover` sections with their types, defaults and valid ranges.
std::vector<io::SceneKey> roverNodeConfigKeys();

}  // namespace fedem_terramechanics
