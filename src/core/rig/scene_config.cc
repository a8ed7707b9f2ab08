#include "fedem_terramechanics/core/rig/scene_config.h"

namespace fedem_terramechanics {
namespace core {

RigMode rigModeFromName(const std::string& name) {
  if (name == "slip") return RigMode::kSlip;
  if (name == "free") return RigMode::kFree;
  throw Error("unknown rig mode '" + name + "' (valid: slip, free)");
}

const char* rigModeName(RigMode mode) { return mode == RigMode::kSlip ? "slip" : "free"; }

void SceneConfig::validate() const {
  ValidationReport r;
  validate(r);
  r.throwIfAny();
}

void SceneConfig::validate(ValidationReport& r) const {
  r.require(finitePositive(rig.vertical_load_n, 1e7), "rig.vertical_load_n", rig.vertical_load_n, "(0, 1e7]");
  r.require(finiteIn(rig.vertical_mass_kg, 0.0, 1e6), "rig.vertical_mass_kg", rig.vertical_mass_kg,
            "[0, 1e6] (0 = load / g)");
  r.require(finiteIn(rig.carriage_mass_kg, 0.0, 1e6), "rig.carriage_mass_kg", rig.carriage_mass_kg,
            "[0, 1e6] (0 = vertical mass)");
  r.require(finiteIn(rig.towing_load_n, -1e7, 1e7), "rig.towing_load_n", rig.towing_load_n, "[-1e7, 1e7]");
  r.require(finiteIn(rig.initial_x_m, -1e4, 1e4), "rig.initial_x_m", rig.initial_x_m, "[-1e4, 1e4]");
  r.require(finiteIn(rig.lane_y_m, -1e4, 1e4), "rig.lane_y_m", rig.lane_y_m, "[-1e4, 1e4]");
  r.require(finiteIn(rig.initial_clearance_m, 0.0, 1.0), "rig.initial_clearance_m", rig.initial_clearance_m,
            "[0, 1]");
  r.require(finitePositive(rig.approach_speed_m_s, 10.0), "rig.approach_speed_m_s", rig.approach_speed_m_s,
            "(0, 10]");
  r.require(finiteIn(rig.load_ramp_time_s, 0.0, 1e3), "rig.load_ramp_time_s", rig.load_ramp_time_s,
            "[0, 1e3]");
  r.require(finiteIn(rig.settle_time_s, 0.0, 1e3), "rig.settle_time_s", rig.settle_time_s, "[0, 1e3]");
  r.require(finiteIn(rig.settle_damping_rate_per_s, 0.0, 1e5), "rig.settle_damping_rate_per_s",
            rig.settle_damping_rate_per_s, "[0, 1e5]");
  r.require(finitePositive(rig.max_angular_velocity_rad_s, 1e4), "rig.max_angular_velocity_rad_s",
            rig.max_angular_velocity_rad_s, "(0, 1e4]");
  r.require(finitePositive(rig.max_linear_velocity_m_s, 1e3), "rig.max_linear_velocity_m_s",
            rig.max_linear_velocity_m_s, "(0, 1e3]");

  bool known = false;
  for (const auto& n : terrainModelNames()) known = known || n == terrain.model;
  if (!known)
    r.add("terrain.model = '" + terrain.model + "' is not a terrain model (valid: " + terrainModelList() +
          ")");
  const auto& g = terrain.rigid;
  r.require(finiteIn(g.x_start_m, -1e4, 1e4), "terrain.rigid.x_start_m", g.x_start_m, "[-1e4, 1e4]");
  r.require(finitePositive(g.length_m, 1e4), "terrain.rigid.length_m", g.length_m, "(0, 1e4]");
  r.require(finitePositive(g.width_m, 1e4), "terrain.rigid.width_m", g.width_m, "(0, 1e4]");
  r.require(finiteIn(g.surface_z_m, -1e4, 1e4), "terrain.rigid.surface_z_m", g.surface_z_m, "[-1e4, 1e4]");
  r.require(g.cells_x >= 1 && g.cells_x <= 100000, "terrain.rigid.cells_x", g.cells_x, "[1, 100000]");
  r.require(g.cells_y >= 1 && g.cells_y <= 100000, "terrain.rigid.cells_y", g.cells_y, "[1, 100000]");
  g.material.validate("terrain.rigid.material", r);
  if (terrain.model == "dem") terrain.dem.validate("terrain.dem", r);
  if (terrain.model == "wong_reece") terrain.wong_reece.validate("terrain.wong_reece", r);

  wheel.material.validate("wheel.material", r);
  r.require(wheel.contact_slices >= 1 && wheel.contact_slices <= 1000, "wheel.contact_slices",
            wheel.contact_slices, "[1, 1000]");
  r.require(wheel.mesh_probe_radius_m == 0.0 || finitePositive(wheel.mesh_probe_radius_m, 10.0),
            "wheel.mesh_probe_radius_m", wheel.mesh_probe_radius_m, "0 (from the mesh) or (0, 10]");
  r.require(finitePositive(wheel.mesh_probe_overlap_fraction, 0.25), "wheel.mesh_probe_overlap_fraction",
            wheel.mesh_probe_overlap_fraction, "(0, 0.25]");
  wheel.terrain_contact.validate("wheel.terrain_contact", r);

  r.require(finitePositive(integrator.time_step_s, 1.0), "integrator.time_step_s", integrator.time_step_s,
            "(0, 1]");
  r.require(finitePositive(integrator.max_step_fraction, 100.0), "integrator.max_step_fraction",
            integrator.max_step_fraction, "(0, 100]");
  r.require(finitePositive(guards.max_speed_m_s, 1e6), "guards.max_speed_m_s", guards.max_speed_m_s,
            "(0, 1e6]");
  r.require(finitePositive(guards.max_overlap_fraction, 1.0), "guards.max_overlap_fraction",
            guards.max_overlap_fraction, "(0, 1]");
}

}  // namespace core
}  // namespace fedem_terramechanics
