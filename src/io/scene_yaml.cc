#include "fedem_terramechanics/io/scene_yaml.h"

#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "fedem_terramechanics/core/read_file.h"
#include "fedem_terramechanics/io/data_paths.h"
#include "fedem_terramechanics/io/schema.h"

namespace fedem_terramechanics {
namespace io {
namespace {
using namespace core;

// The scene's schema, written once and used both to read and to write.
template <class V>
void visitMaterial(V& v, Material& m) {
  v.field("youngs_modulus_pa", m.youngs_modulus_pa);
  v.field("poisson_ratio", m.poisson_ratio);
  v.field("density_kg_m3", m.density_kg_m3);
}

template <class V>
void visitContact(V& v, ContactPairParams& c) {
  v.field("friction", c.friction);
  v.field("rolling_friction", c.rolling_friction);
  v.enumField("rolling_model", c.rolling_model, &rollingModelFromName, &rollingModelName);
  v.field("rolling_damping_ratio", c.rolling_damping_ratio);
  v.enumField("damping_model", c.damping_model, &dampingModelFromName, &dampingModelName);
  v.field("restitution", c.restitution);
  v.field("normal_damping_rate_per_s", c.normal_damping_rate_per_s);
  v.field("tangential_damping_rate_per_s", c.tangential_damping_rate_per_s);
}

template <class V>
void visitScene(V& v, SceneConfig& s) {
  v.section("rig", [&](V& r) {
    r.enumField("mode", s.rig.mode, &rigModeFromName, &rigModeName);
    r.field("vertical_load_n", s.rig.vertical_load_n);
    r.field("vertical_mass_kg", s.rig.vertical_mass_kg);
    r.field("carriage_mass_kg", s.rig.carriage_mass_kg);
    r.field("towing_load_n", s.rig.towing_load_n);
    r.field("initial_x_m", s.rig.initial_x_m);
    r.field("lane_y_m", s.rig.lane_y_m);
    r.field("initial_clearance_m", s.rig.initial_clearance_m);
    r.field("approach_speed_m_s", s.rig.approach_speed_m_s);
    r.field("load_ramp_time_s", s.rig.load_ramp_time_s);
    r.field("settle_time_s", s.rig.settle_time_s);
    r.field("settle_damping_rate_per_s", s.rig.settle_damping_rate_per_s);
    r.field("max_angular_velocity_rad_s", s.rig.max_angular_velocity_rad_s);
    r.field("max_linear_velocity_m_s", s.rig.max_linear_velocity_m_s);
  });
  v.section("terrain", [&](V& t) {
    t.field("model", s.terrain.model);
    t.section("rigid", [&](V& g) {
      g.field("x_start_m", s.terrain.rigid.x_start_m);
      g.field("length_m", s.terrain.rigid.length_m);
      g.field("width_m", s.terrain.rigid.width_m);
      g.field("surface_z_m", s.terrain.rigid.surface_z_m);
      g.field("cells_x", s.terrain.rigid.cells_x);
      g.field("cells_y", s.terrain.rigid.cells_y);
      g.section("material", [&](V& m) { visitMaterial(m, s.terrain.rigid.material); });
    });
    t.section("wong_reece", [&](V& w) {
      WongReeceConfig& c = s.terrain.wong_reece;
      w.field("soil", c.soil);
      w.section("custom", [&](V& k) {
        k.field("n", c.custom.n);
        k.field("k_c", c.custom.k_c);
        k.field("k_phi", c.custom.k_phi);
        k.field("cohesion_pa", c.custom.cohesion_pa);
        k.field("friction_angle_deg", c.custom.friction_angle_deg);
        k.field("shear_modulus_m", c.custom.shear_modulus_m);
        k.field("c1", c.custom.c1);
        k.field("c2", c.custom.c2);
        k.field("rear_ratio", c.custom.rear_ratio);
      });
      w.field("x_start_m", c.x_start_m);
      w.field("length_m", c.length_m);
      w.field("width_m", c.width_m);
      w.field("surface_z_m", c.surface_z_m);
      w.field("quadrature_points", c.quadrature_points);
      w.field("max_sinkage_fraction", c.max_sinkage_fraction);
      w.field("damping_ratio", c.damping_ratio);
      w.field("rut_cell_m", c.rut_cell_m);
    });
    t.section("dem", [&](V& d) {
      DemTerrainConfig& c = s.terrain.dem;
      d.field("bed_file", c.bed_file);
      d.field("level_strip_with_bed", c.level_strip_with_bed);
      d.field("coarse_grain", c.coarse_grain);
      d.section("active_region", [&](V& a) {
        a.field("enabled", c.active_region.enabled);
        a.field("behind_m", c.active_region.behind_m);
        a.field("ahead_m", c.active_region.ahead_m);
      });
      d.field("bin_lo_m", c.bin_lo);
      d.field("bin_hi_m", c.bin_hi);
      d.section("sand", [&](V& sand) {
        sand.section("material", [&](V& m) { visitMaterial(m, c.dem.particle_material); });
        sand.section("contact", [&](V& k) { visitContact(k, c.dem.particle_contact); });
      });
      d.section("bin_material", [&](V& m) { visitMaterial(m, c.bin_material); });
      d.section("bin_contact", [&](V& k) { visitContact(k, c.bin_contact); });
      d.section("wheel_contact", [&](V& k) { visitContact(k, c.wheel_contact); });
      d.field("time_step_s", c.dem.time_step_s);
      d.field("skin_m", c.dem.skin_m);
      d.field("domain_lo_m", c.dem.domain_lo);
      d.field("domain_hi_m", c.dem.domain_hi);
      d.field("rayleigh_fraction", c.dem.rayleigh_fraction);
      d.field("steps_per_collision", c.dem.steps_per_collision);
      d.field("impact_speed_m_s", c.dem.impact_speed_m_s);
      d.field("allow_unstable_time_step", c.dem.allow_unstable_time_step);
      d.field("generation_method", c.generation_method);
      d.section("generation", [&](V& g) {
        g.field("seed", c.generation.seed);
        g.field("radius_min_m", c.generation.radius_min_m);
        g.field("radius_max_m", c.generation.radius_max_m);
        g.field("target_count", c.generation.target_count);
        g.field("compression_passes", c.generation.compression_passes);
        g.field("max_tilt_deg", c.generation.max_tilt_deg);
        g.field("layer_height_m", c.generation.layer_height_m);
        g.field("loose_fraction", c.generation.loose_fraction);
        g.field("max_failures", c.generation.max_failures);
        g.field("rolling", c.generation.rolling);
      });
      d.section("consolidation", [&](V& k) {
        k.field("max_time_s", c.consolidation.max_time_s);
        k.field("check_interval_s", c.consolidation.check_interval_s);
        k.field("ke_fraction", c.consolidation.ke_fraction);
        k.field("flat_window_s", c.consolidation.flat_window_s);
        k.field("flat_fraction", c.consolidation.flat_fraction);
        k.field("min_time_s", c.consolidation.min_time_s);
        k.field("packing_friction", c.consolidation.packing_friction);
      });
      d.section("guards", [&](V& g) {
        g.field("max_speed_m_s", c.dem.guards.max_speed_m_s);
        g.field("max_overlap_fraction", c.dem.guards.max_overlap_fraction);
        g.field("max_surface_overlap_fraction", c.dem.guards.max_surface_overlap_fraction);
        g.field("max_energy_gain_fraction", c.dem.guards.max_energy_gain_fraction);
        g.field("checkpoint_interval_steps", c.dem.guards.checkpoint_interval_steps);
        g.field("remove_escaped", c.dem.guards.remove_escaped);
      });
      d.section("sleep", [&](V& z) {
        z.field("enabled", c.dem.sleep.enabled);
        z.field("speed_m_s", c.dem.sleep.speed_m_s);
        z.field("wake_speed_m_s", c.dem.sleep.wake_speed_m_s);
        z.field("rest_steps", c.dem.sleep.rest_steps);
        z.field("wake_distance_m", c.dem.sleep.wake_distance_m);
      });
    });
  });
  v.section("wheel", [&](V& w) {
    w.section("material", [&](V& m) { visitMaterial(m, s.wheel.material); });
    w.field("contact_slices", s.wheel.contact_slices);
    w.field("mesh_probe_radius_m", s.wheel.mesh_probe_radius_m);
    w.field("mesh_probe_overlap_fraction", s.wheel.mesh_probe_overlap_fraction);
    w.section("terrain_contact", [&](V& c) { visitContact(c, s.wheel.terrain_contact); });
  });
  v.section("integrator", [&](V& i) {
    i.field("time_step_s", s.integrator.time_step_s);
    i.field("max_step_fraction", s.integrator.max_step_fraction);
    i.field("allow_unstable_time_step", s.integrator.allow_unstable_time_step);
  });
  v.section("guards", [&](V& g) {
    g.field("max_speed_m_s", s.guards.max_speed_m_s);
    g.field("max_overlap_fraction", s.guards.max_overlap_fraction);
  });
}

}  // namespace

std::string schemaPathOf(const std::string& check_path) {
  static const std::pair<const char*, const char*> kCheckToKey[] = {
      {"terrain.dem.particle_material.", "terrain.dem.sand.material."},
      {"terrain.dem.particle_contact.", "terrain.dem.sand.contact."},
  };
  for (const auto& [from, to] : kCheckToKey) {
    const std::string prefix = from;
    if (check_path.compare(0, prefix.size(), prefix) == 0) return to + check_path.substr(prefix.size());
  }
  return check_path;
}

SceneConfig sceneFromYaml(const YAML::Node& root, const std::string& source) {
  SceneConfig scene;
  ValidationReport report;
  {
    Reader reader(root, "", report);
    for (const char* section : {kNodeSection, kCosimSection, kRoverSection, kRoverNodeSection})
      reader.leave(section);
    visitScene(reader, scene);
  }  // unknown keys are reported when the readers close
  // Range checks run too (on the defaults where a value could not be read): one report for all.
  std::vector<std::string> problems;
  for (const auto& s : report.problems()) problems.push_back(source + ": " + s);
  try {
    scene.validate();
  } catch (const ConfigError& e) {
    for (const auto& s : e.problems()) problems.push_back(source + ": " + schemaPathOf(s));
  }
  if (!problems.empty()) throw ConfigError(problems);
  return scene;
}

YAML::Node loadSceneYaml(const std::string& path) {
  try {
    core::requireRegularFile(path, "scene file");
  } catch (const Error& e) {
    throw ConfigError({e.what()});
  }
  std::ifstream in(path);
  if (!in) throw ConfigError({"cannot open scene file '" + path + "'"});
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError({path + ": not valid YAML: " + e.what()});
  }
  return root;
}

SceneConfig loadSceneFile(const std::string& path) { return sceneFromYaml(loadSceneYaml(path), path); }

std::vector<SceneKey> sceneKeys() {
  SceneConfig defaults;
  std::vector<SceneKey> keys;
  Documenter d("", keys);
  visitScene(d, defaults);
  return keys;
}

YAML::Node sceneToYaml(const SceneConfig& scene) {
  SceneConfig copy = scene;
  YAML::Node root;
  Writer w(root);
  visitScene(w, copy);
  return root;
}

void resolveDataPaths(SceneConfig& scene, const PackageResolver& resolve_package) {
  if (scene.terrain.model == "dem")
    scene.terrain.dem.bed_file = dataPath(scene.terrain.dem.bed_file, resolve_package);
}

}  // namespace io
}  // namespace fedem_terramechanics
