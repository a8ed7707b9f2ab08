// The rover's settings (the scene file's `rover` section): which links are its wheels, where it starts,
// its coupling period to the terrain.
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace vehicle {

struct RoverConfig {
  /// The URDF links the terrain carries, each on a continuous or revolute joint whose axle is the y
  /// axis of its parent link; the order of every per-wheel list.
  std::vector<std::string> wheel_links = {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr"};
  double initial_x_m = 0.0;  ///< the chassis origin's start over the ground [m]
  double initial_y_m = 0.0;
  double initial_yaw_rad = 0.0;
  double initial_clearance_m = 0.005;  ///< between the lowest rim and the ground under it at start [m]
  /// The coupling period (a whole number of the terrain's steps, integrator.time_step_s); 0: one step.
  double exchange_period_s = 0.0;
  /// A load the chassis carries: a point mass at payload_xyz_m in the chassis (root link) frame,
  /// added to the URDF's chassis (its mass, centre of mass and inertia) [kg].
  double payload_kg = 0.0;
  std::vector<double> payload_xyz_m = {0.0, 0.0, 0.0};  ///< [m]

  /// Checks every value into `report` (paths "rover.<key>").
  void validate(core::ValidationReport& report) const;
};

template <class V>
void visitRoverConfig(V& v, RoverConfig& c) {
  v.field("wheel_links", c.wheel_links);
  v.field("initial_x_m", c.initial_x_m);
  v.field("initial_y_m", c.initial_y_m);
  v.field("initial_yaw_rad", c.initial_yaw_rad);
  v.field("initial_clearance_m", c.initial_clearance_m);
  v.field("exchange_period_s", c.exchange_period_s);
  v.field("payload_kg", c.payload_kg);
  v.field("payload_xyz_m", c.payload_xyz_m);
}

}  // namespace vehicle
}  // namespace fedem_terramechanics
