// The co-simulation terrain node's own settings (the scene file's `cosim` section, or ~cosim/...
// parameters): which URDF links are its bodies, the exchange period, its frames and rates. The
// terrain's settings are the scene's (core::SceneConfig: terrain, wheel contact, integrator, guards).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/scene_config.h"
#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {

struct TerrainNodeConfig {
  /// The bodies: wheel links of robot_description, each on a continuous or revolute joint whose axle is
  /// the y axis of its parent link (the order of every exchange's lists).
  std::vector<std::string> body_links = {"wheel"};
  /// The mass each body's vertical motion moves (its share of the vehicle): one per link, or one for
  /// all. It sets the damping of the wheel's contacts with hard ground and the stable step; the default
  /// is the seed's rig, 1295 N / g [kg].
  std::vector<double> vertical_masses_kg = {132.0};
  /// Simulated time each exchange advances: a whole number of integrator.time_step_s [s].
  double exchange_period_s = 2.0e-4;
  std::string world_frame = "world";  ///< the frame of the poses, twists, wrenches and the cloud
  double cloud_rate_hz = 5.0;         ///< terrain PointCloud2, built only when subscribed [Hz, sim time]
  int cloud_stride = 1;               ///< keep every n-th terrain point in the cloud
  double diagnostics_rate_hz = 1.0;   ///< /diagnostics [Hz, wall time]
  /// No exchange for this long (since the last one, or the start) ends the run, exit 3: a partner that
  /// died does not leave the terrain waiting for ever. 0: wait for ever [s, wall time].
  double timeout_s = 0.0;
  /// 0: run until shut down; else stop (exit 0) once the terrain's time reaches this [s, sim time].
  double end_time_s = 0.0;
  int threads = 0;  ///< threads of the terrain's engine (0: OpenMP's choice)
  /// Where a terrain that stops writes its last good state (relative: under the data directory).
  std::string state_file = "fedem_terrain_state.bin";

  /// Checks every value into `report` (paths "cosim.<key>").
  void validate(core::ValidationReport& report) const;
  /// Body k's vertical mass (the one value, or the k-th).
  double verticalMass(std::size_t k) const {
    return vertical_masses_kg.size() == 1 ? vertical_masses_kg[0] : vertical_masses_kg.at(k);
  }
};

template <class V>
void visitTerrainNodeConfig(V& v, TerrainNodeConfig& c) {
  v.field("body_links", c.body_links);
  v.field("vertical_masses_kg", c.vertical_masses_kg);
  v.field("exchange_period_s", c.exchange_period_s);
  v.field("world_frame", c.world_frame);
  v.field("cloud_rate_hz", c.cloud_rate_hz);
  v.field("cloud_stride", c.cloud_stride);
  v.field("diagnostics_rate_hz", c.diagnostics_rate_hz);
  v.field("timeout_s", c.timeout_s);
  v.field("end_time_s", c.end_time_s);
  v.field("threads", c.threads);
  v.field("state_file", c.state_file);
}

/// What the terrain node runs: its own settings and the scene's.
struct TerrainNodeScene {
  TerrainNodeConfig cosim;
  core::SceneConfig scene;
};

/// Reads and validates both from one YAML map (a scene file with a `cosim` section, or the node's
/// private parameters); every problem of either is reported at once, prefixed with `source`.
TerrainNodeScene terrainNodeSceneFromYaml(const YAML::Node& root, const std::string& source);
/// The keys of the `cosim` section with their types, defaults and valid ranges.
std::vector<io::SceneKey> terrainNodeConfigKeys();

}  // namespace fedem_terramechanics
