#include "fedem_terramechanics/ros/rover_node_config.h"

#include "fedem_terramechanics/io/settings_section.h"

namespace fedem_terramechanics {

void RoverNodeConfig::validate(core::ValidationReport& r) const {
  r.require(!odom_frame.empty(), "rover_node.odom_frame", "''", "non-empty frame names");
  r.require(core::finitePositive(publish_rate_hz, 1e5), "rover_node.publish_rate_hz", publish_rate_hz,
            "(0, 1e5]");
  r.require(core::finitePositive(cloud_rate_hz, 1e3), "rover_node.cloud_rate_hz", cloud_rate_hz, "(0, 1e3]");
  r.require(cloud_stride >= 1 && cloud_stride <= 1000000, "rover_node.cloud_stride", cloud_stride,
            "[1, 1e6]");
  r.require(core::finitePositive(diagnostics_rate_hz, 1e3), "rover_node.diagnostics_rate_hz",
            diagnostics_rate_hz, "(0, 1e3]");
  r.require(core::finiteIn(real_time_factor_cap, 0.0, 1e6), "rover_node.real_time_factor_cap",
            real_time_factor_cap, "[0, 1e6] (0 = no cap)");
  r.require(core::finitePositive(control_period_s, 10.0), "rover_node.control_period_s", control_period_s,
            "(0, 10]");
  r.require(core::finiteIn(lock_step_timeout_s, 0.0, 1e6), "rover_node.lock_step_timeout_s",
            lock_step_timeout_s, "[0, 1e6] s (0 = wait for ever)");
  r.require(core::finiteIn(command_timeout_s, 0.0, 1e6), "rover_node.command_timeout_s", command_timeout_s,
            "[0, 1e6] s (0 = hold the last)");
  r.require(core::finiteIn(end_time_s, 0.0, 1e6), "rover_node.end_time_s", end_time_s,
            "[0, 1e6] (0 = no end)");
  r.require(threads >= 0 && threads <= 4096, "rover_node.threads", threads,
            "[0, 4096] (0 = OpenMP's choice)");
  r.require(core::finitePositive(terrain_timeout_s, 1e6), "rover_node.terrain_timeout_s", terrain_timeout_s,
            "(0, 1e6] s");
  r.require(terrain_node.empty() || terrain_node[0] == '/', "rover_node.terrain_node",
            "'" + terrain_node + "'", "empty, or a node's full name (/namespace/name)");
}

namespace {
void visitNode(io::Reader& v, RoverNodeConfig& c) { visitRoverNodeConfig(v, c); }
void visitRover(io::Reader& v, vehicle::RoverConfig& c) { vehicle::visitRoverConfig(v, c); }
void documentNode(io::Documenter& v, RoverNodeConfig& c) { visitRoverNodeConfig(v, c); }
void documentRover(io::Documenter& v, vehicle::RoverConfig& c) { vehicle::visitRoverConfig(v, c); }
}  // namespace

RoverNodeScene roverNodeSceneFromYaml(const YAML::Node& root, const std::string& source) {
  RoverNodeScene out;
  core::ValidationReport report;
  io::readSettingsSection(root, io::kRoverNodeSection, visitNode, out.node, report);
  io::readSettingsSection(root, io::kRoverSection, visitRover, out.rover, report);
  io::readSceneAfterSections(root, source, report, out.scene);
  return out;
}

std::vector<io::SceneKey> roverNodeConfigKeys() {
  std::vector<io::SceneKey> keys = io::settingsKeys<RoverNodeConfig>(io::kRoverNodeSection, documentNode);
  for (const io::SceneKey& k : io::settingsKeys<vehicle::RoverConfig>(io::kRoverSection, documentRover))
    keys.push_back(k);
  return keys;
}

}  // namespace fedem_terramechanics
