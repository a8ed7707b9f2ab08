#include "fedem_terramechanics/ros/terrain_node_config.h"

#include <cmath>

#include "fedem_terramechanics/io/settings_section.h"

namespace fedem_terramechanics {

void TerrainNodeConfig::validate(core::ValidationReport& r) const {
  r.requireNames("cosim.body_links", body_links, 64, "link");
  r.require(vertical_masses_kg.size() == 1 || vertical_masses_kg.size() == body_links.size(),
            "cosim.vertical_masses_kg", std::to_string(vertical_masses_kg.size()) + " masses",
            "one, or one per link of cosim.body_links");
  for (double m : vertical_masses_kg)
    r.require(core::finitePositive(m, 1e6), "cosim.vertical_masses_kg", m, "(0, 1e6] kg");
  r.require(core::finitePositive(exchange_period_s, 10.0), "cosim.exchange_period_s", exchange_period_s,
            "(0, 10] s, a whole number of integrator.time_step_s");
  r.require(!world_frame.empty(), "cosim.world_frame", "''", "non-empty frame names");
  r.require(core::finitePositive(cloud_rate_hz, 1e3), "cosim.cloud_rate_hz", cloud_rate_hz, "(0, 1e3]");
  r.require(cloud_stride >= 1 && cloud_stride <= 1000000, "cosim.cloud_stride", cloud_stride, "[1, 1e6]");
  r.require(core::finitePositive(diagnostics_rate_hz, 1e3), "cosim.diagnostics_rate_hz", diagnostics_rate_hz,
            "(0, 1e3]");
  r.require(core::finiteIn(timeout_s, 0.0, 1e6), "cosim.timeout_s", timeout_s,
            "[0, 1e6] s (0 = wait for ever)");
  r.require(core::finiteIn(end_time_s, 0.0, 1e6), "cosim.end_time_s", end_time_s, "[0, 1e6] (0 = no end)");
  r.require(!state_file.empty(), "cosim.state_file", "''", "a file name");
  r.require(threads >= 0 && threads <= 4096, "cosim.threads", threads, "[0, 4096] (0 = OpenMP's choice)");
}

namespace {
void visit(io::Reader& v, TerrainNodeConfig& c) { visitTerrainNodeConfig(v, c); }
void document(io::Documenter& v, TerrainNodeConfig& c) { visitTerrainNodeConfig(v, c); }
}  // namespace

TerrainNodeScene terrainNodeSceneFromYaml(const YAML::Node& root, const std::string& source) {
  TerrainNodeScene out;
  io::readSettingsAndScene(root, source, io::kCosimSection, visit, out.cosim, out.scene);
  return out;
}

std::vector<io::SceneKey> terrainNodeConfigKeys() {
  return io::settingsKeys<TerrainNodeConfig>(io::kCosimSection, document);
}

}  // namespace fedem_terramechanics
