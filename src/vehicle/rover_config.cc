#include "fedem_terramechanics/vehicle/rover_config.h"

namespace fedem_terramechanics {
namespace vehicle {

void RoverConfig::validate(core::ValidationReport& r) const {
  r.requireNames("rover.wheel_links", wheel_links, 64, "link");
  r.require(core::finiteIn(initial_x_m, -1e4, 1e4), "rover.initial_x_m", initial_x_m, "[-1e4, 1e4]");
  r.require(core::finiteIn(initial_y_m, -1e4, 1e4), "rover.initial_y_m", initial_y_m, "[-1e4, 1e4]");
  r.require(core::finiteIn(initial_yaw_rad, -10.0, 10.0), "rover.initial_yaw_rad", initial_yaw_rad,
            "[-10, 10]");
  r.require(core::finiteIn(initial_clearance_m, 0.0, 1.0), "rover.initial_clearance_m", initial_clearance_m,
            "[0, 1]");
  r.require(core::finiteIn(exchange_period_s, 0.0, 1.0), "rover.exchange_period_s", exchange_period_s,
            "[0, 1] s, a whole number of integrator.time_step_s (0: one step)");
  r.require(core::finiteIn(payload_kg, 0.0, 1e5), "rover.payload_kg", payload_kg, "[0, 1e5] kg");
  bool xyz_ok = payload_xyz_m.size() == 3;
  for (double v : payload_xyz_m) xyz_ok = xyz_ok && core::finiteIn(v, -100.0, 100.0);
  r.require(xyz_ok, "rover.payload_xyz_m", payload_xyz_m.size(), "3 numbers in [-100, 100] m (x, y, z)");
}

}  // namespace vehicle
}  // namespace fedem_terramechanics
