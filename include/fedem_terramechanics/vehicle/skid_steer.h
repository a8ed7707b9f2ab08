// A skid-steer drive: a body twist (forward speed v, yaw rate w) as wheel spin rates. With the signs of
// REP 103 (a positive yaw rate turns counter-clockwise seen from above), the wheels on the left (+y of
// the chassis) turn at (v - w t / 2) / r and those on the right at (v + w t / 2) / r; t is the track (the
// mean distance between the left and the right wheels' centres) and r the wheels' mean radius, both from the
// rover as loaded.
#pragma once

#include <vector>

#include "fedem_terramechanics/vehicle/rover_simulation.h"

namespace fedem_terramechanics {
namespace vehicle {

struct SkidSteer {
  double track_m = 0.0;
  double radius_m = 0.0;
  std::vector<int> side;  ///< per wheel: +1 left, -1 right

  /// The wheel spin rates for forward speed v [m/s] and yaw rate w [rad/s] (rad/s, per wheel).
  std::vector<double> wheelSpeeds(double v_m_s, double yaw_rate_rad_s) const;
};

/// The drive of `rover`'s wheels from where they stand in the chassis frame. Throws core::Error when a
/// wheel is on the chassis's centre line or a side has no wheel.
SkidSteer skidSteerOf(const RoverSimulation& rover);

}  // namespace vehicle
}  // namespace fedem_terramechanics
