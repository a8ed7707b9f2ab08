// The one rotation of a contact's history into its present plane, shared by the Mindlin tangential
// spring (hertz_mindlin.h) and the elastic-plastic rolling spring (rolling_resistance.h).
#pragma once

#include <algorithm>
#include <cmath>

namespace fedem_terramechanics {
namespace core {

/// The spring s stored at an earlier step, carried into the plane normal to the present unit normal
/// n with its length kept (the contact has rotated since): the part of s along n is removed and the
/// rest scaled back to |s|, into p.
__attribute__((always_inline)) inline void rotateIntoContactPlane(double nx, double ny, double nz, double sx,
                                                                  double sy, double sz, double& px,
                                                                  double& py, double& pz) {
  const double old_len2 = sx * sx + sy * sy + sz * sz;
  const double s_n = sx * nx + sy * ny + sz * nz;
  px = sx - s_n * nx, py = sy - s_n * ny, pz = sz - s_n * nz;
  const double new_len2 = px * px + py * py + pz * pz;
  // (new_len2 = 0 means the projected spring is zero, and any finite factor keeps it so.)
  const double keep = std::sqrt(old_len2 / std::max(new_len2, 1e-200));
  px = px * keep;
  py = py * keep;
  pz = pz * keep;
}

}  // namespace core
}  // namespace fedem_terramechanics
