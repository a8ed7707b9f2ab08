#include "fedem_terramechanics/vehicle/skid_steer.h"

#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace vehicle {

std::vector<double> SkidSteer::wheelSpeeds(double v, double w) const {
  std::vector<double> out;
  for (int s : side) out.push_back((v - s * w * 0.5 * track_m) / radius_m);
  return out;
}

SkidSteer skidSteerOf(const RoverSimulation& rover) {
  SkidSteer d;
  const Eigen::Isometry3d to_chassis = rover.chassisPose().inverse();
  double left = 0.0, right = 0.0, radius = 0.0;
  int n_left = 0, n_right = 0;
  for (std::size_t k = 0; k < rover.wheelCount(); ++k) {
    const double y = (to_chassis * rover.wheelStates()[k].kinematics.pose.translation()).y();
    if (std::abs(y) < 1e-6)
      throw core::Error("skid steer: wheel '" + rover.wheelLinks()[k] + "' is on the chassis's centre line");
    d.side.push_back(y > 0.0 ? 1 : -1);
    (y > 0.0 ? left : right) += y;
    ++(y > 0.0 ? n_left : n_right);
    radius += rover.wheels()[k].geometry.radius_m;
  }
  if (n_left == 0 || n_right == 0) throw core::Error("skid steer: the rover has wheels on one side only");
  d.track_m = left / n_left - right / n_right;
  d.radius_m = radius / double(rover.wheelCount());
  return d;
}

}  // namespace vehicle
}  // namespace fedem_terramechanics
