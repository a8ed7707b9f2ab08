#include "fedem_terramechanics/ros/node_config.h"

#include "fedem_terramechanics/io/settings_section.h"

namespace fedem_terramechanics {
void NodeConfig::validate(core::ValidationReport& r) const {
  r.require(!wheel_link.empty(), "node.wheel_link", "''", "non-empty link names");
  r.require(!wheel_joint.empty(), "node.wheel_joint", "''", "non-empty joint names");
  r.require(!world_frame.empty(), "node.world_frame", "''", "non-empty frame names");
  r.require(!hub_frame.empty(), "node.hub_frame", "''", "non-empty frame names");
  r.require(wrench_frame == "hub" || wrench_frame == "wheel", "node.wrench_frame", "'" + wrench_frame + "'",
            "{hub, wheel}");
  r.require(core::finitePositive(publish_rate_hz, 1e5), "node.publish_rate_hz", publish_rate_hz, "(0, 1e5]");
  r.require(core::finitePositive(cloud_rate_hz, 1e3), "node.cloud_rate_hz", cloud_rate_hz, "(0, 1e3]");
  r.require(cloud_stride >= 1 && cloud_stride <= 1000000, "node.cloud_stride", cloud_stride, "[1, 1e6]");
  r.require(core::finiteIn(cloud_behind_m, 0.0, 1e4), "node.cloud_behind_m", cloud_behind_m,
            "[0, 1e4] (0 = no limit)");
  r.require(core::finiteIn(cloud_ahead_m, 0.0, 1e4), "node.cloud_ahead_m", cloud_ahead_m,
            "[0, 1e4] (0 = no limit)");
  r.require(core::finitePositive(diagnostics_rate_hz, 1e3), "node.diagnostics_rate_hz", diagnostics_rate_hz,
            "(0, 1e3]");
  r.require(core::finiteIn(real_time_factor_cap, 0.0, 1e6), "node.real_time_factor_cap", real_time_factor_cap,
            "[0, 1e6] (0 = no cap)");
  r.require(core::finitePositive(control_period_s, 10.0), "node.control_period_s", control_period_s,
            "(0, 10]");
  r.require(core::finiteIn(lock_step_timeout_s, 0.0, 1e6), "node.lock_step_timeout_s", lock_step_timeout_s,
            "[0, 1e6] s (0 = wait for ever)");
  r.require(core::finiteIn(end_time_s, 0.0, 1e6), "node.end_time_s", end_time_s, "[0, 1e6] (0 = no end)");
  r.require(core::finiteIn(checkpoint_period_s, 0.0, 1e6), "node.checkpoint_period_s", checkpoint_period_s,
            "[0, 1e6] s (0 = none)");
  r.require(threads >= 0 && threads <= 4096, "node.threads", threads, "[0, 4096] (0 = OpenMP's choice)");
}

NodeScene nodeSceneFromYaml(const YAML::Node& root, const std::string& source) {
  NodeScene out;
  io::readSettingsAndScene(
      root, source, io::kNodeSection, [](auto& v, NodeConfig& c) { visitNodeConfig(v, c); }, out.node,
      out.scene);
  return out;
}

NodeScene loadNodeSceneFile(const std::string& path) {
  return nodeSceneFromYaml(io::loadSceneYaml(path), path);
}

YAML::Node nodeConfigToYaml(const NodeConfig& config) {
  NodeConfig copy = config;
  YAML::Node root;
  io::Writer w(root);
  visitNodeConfig(w, copy);
  return root;
}

std::vector<io::SceneKey> nodeConfigKeys() {
  return io::settingsKeys<NodeConfig>(io::kNodeSection,
                                      [](auto& v, NodeConfig& c) { visitNodeConfig(v, c); });
}

}  // namespace fedem_terramechanics
