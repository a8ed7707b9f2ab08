// The simulator node's own settings: its frames, rates, clock mode, state and checkpoint files (the scene
// file's `node` section, or ~node/... parameters). The simulation's settings are core::SceneConfig.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {

struct NodeConfig {
  std::string wheel_link = "wheel";         ///< URDF link of the wheel
  std::string wheel_joint = "wheel_joint";  ///< URDF joint driving it (continuous or revolute)
  std::string world_frame = "world";        ///< fixed frame of tf, wheel_state and terrain_cloud
  /// Put before the rig's frames (the URDF's carriage and wheel links, the hub): "a/" for a second
  /// simulator beside the first.
  std::string frame_prefix;
  std::string hub_frame = "wheel_hub";  ///< at the wheel centre, axes of the world: x along travel, z up
  std::string wrench_frame = "hub";     ///< wheel_wrench expressed in: hub | wheel (the spinning link)
  double publish_rate_hz = 100.0;       ///< state, wrench, joint states, tf [Hz, sim time]
  double cloud_rate_hz = 5.0;           ///< terrain PointCloud2, built only when subscribed [Hz]
  int cloud_stride = 1;                 ///< keep every n-th terrain point in the cloud
  /// The cloud holds only the terrain within this distance behind / ahead of the wheel centre along x
  /// (the particles that matter; 0: no limit) [m].
  double cloud_behind_m = 0.0, cloud_ahead_m = 0.0;
  double diagnostics_rate_hz = 1.0;   ///< /diagnostics [Hz, wall time]
  double real_time_factor_cap = 0.0;  ///< 0: as fast as possible; else sim/wall speed limit
  bool lock_step = false;             ///< advance one control period per received WheelCommand
  double control_period_s = 0.01;     ///< lock-step period [s]
  /// Lock-step: no command for this long (since the last one, or the start) ends the run, with its
  /// checkpoint written, exit 3: a controller that died does not leave the simulator waiting for
  /// ever. 0: wait for ever (the node warns every 5 s) [s, wall time].
  double lock_step_timeout_s = 0.0;
  double end_time_s = 0.0;  ///< 0: run until shut down; else stop (exit 0) at this sim time
  /// Where save_state (and a diverged run) writes; a relative path is under the data directory
  /// ($ROS_HOME/fedem_terramechanics by default, io/data_paths.h).
  std::string state_file = "fedem_state.bin";
  bool exit_on_divergence = true;  ///< diverged: save the last good state and exit non-zero
  /// A checkpoint of the whole simulation every this much wall time, and at a clean exit (0: none)
  /// [s, wall time]. In lock-step it is taken at a period's start, so a resumed run repeats the
  /// periods that followed it exactly.
  double checkpoint_period_s = 60.0;
  /// Where the checkpoints go (relative: under the data directory); empty: checkpoints/<the node's
  /// name>.bin there, one file per simulator.
  std::string checkpoint_file;
  /// At start, restore the checkpoint file when there is one (and start from the beginning when there
  /// is none); a file of another scene is refused.
  bool resume = false;
  /// At the end of the run, write where its wall time went to this CSV file (core/rig/run_profile.h: by
  /// stage of the pass and by part of the step, with the particle-steps each cost, and the node's own
  /// share; relative: under the data directory); empty: the summary is logged only.
  std::string profile_file;
  /// Threads of the terrain's engine (0: OpenMP's choice, OMP_NUM_THREADS or every core). Read again
  /// once a second while the node runs (the parameter ~node/threads), so that a sweep can give a pass
  /// left running alone the cores the others have freed; the results do not depend on it.
  int threads = 0;

  /// Checks every value into `report` (paths "node.<key>").
  void validate(core::ValidationReport& report) const;
};

/// The node's schema (io/schema.h), the keys of its `node` section.
template <class V>
void visitNodeConfig(V& v, NodeConfig& c) {
  v.field("wheel_link", c.wheel_link);
  v.field("wheel_joint", c.wheel_joint);
  v.field("world_frame", c.world_frame);
  v.field("frame_prefix", c.frame_prefix);
  v.field("hub_frame", c.hub_frame);
  v.field("wrench_frame", c.wrench_frame);
  v.field("publish_rate_hz", c.publish_rate_hz);
  v.field("cloud_rate_hz", c.cloud_rate_hz);
  v.field("cloud_stride", c.cloud_stride);
  v.field("cloud_behind_m", c.cloud_behind_m);
  v.field("cloud_ahead_m", c.cloud_ahead_m);
  v.field("diagnostics_rate_hz", c.diagnostics_rate_hz);
  v.field("real_time_factor_cap", c.real_time_factor_cap);
  v.field("lock_step", c.lock_step);
  v.field("control_period_s", c.control_period_s);
  v.field("lock_step_timeout_s", c.lock_step_timeout_s);
  v.field("end_time_s", c.end_time_s);
  v.field("state_file", c.state_file);
  v.field("exit_on_divergence", c.exit_on_divergence);
  v.field("checkpoint_period_s", c.checkpoint_period_s);
  v.field("checkpoint_file", c.checkpoint_file);
  v.field("resume", c.resume);
  v.field("profile_file", c.profile_file);
  v.field("threads", c.threads);
}

/// What the node runs: its own settings and the simulation's.
struct NodeScene {
  NodeConfig node;
  core::SceneConfig scene;
};

/// Reads and validates both from one YAML map (a scene file, or the node's private parameters);
/// every problem of either is reported at once, prefixed with `source`, in one core::ConfigError.
NodeScene nodeSceneFromYaml(const YAML::Node& root, const std::string& source);
/// The same from a scene file.
NodeScene loadNodeSceneFile(const std::string& path);
/// The node's settings as YAML (the `node` section).
YAML::Node nodeConfigToYaml(const NodeConfig& config);
/// The keys of the `node` section with their types, defaults and valid ranges.
std::vector<io::SceneKey> nodeConfigKeys();

}  // namespace fedem_terramechanics
