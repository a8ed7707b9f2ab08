// Wheel performance measures (seed section 2.2).
#pragma once

#include <cmath>

namespace fedem_terramechanics {
namespace core {

/// Slip in one formula for driving and braking:
///   s = (r w - v) / max(|r w|, |v|)
/// which is s = 1 - v / (r w) for a driven wheel (r w >= v >= 0, s in [0, 1]) and the braking
/// (skid) form s = r w / v - 1 when v > r w (s in [-1, 0)). Zero when both speeds are below 1e-9 m/s.
inline double slipRatio(double radius_m, double omega_rad_s, double v_m_s) {
  const double rw = radius_m * omega_rad_s;
  const double denom = std::max(std::abs(rw), std::abs(v_m_s));
  if (denom < 1e-9) return 0.0;
  return (rw - v_m_s) / denom;
}

/// Linear speed that realises slip s at spin w for a driven wheel: v = (1 - s) r w.
inline double linearVelocityForSlip(double radius_m, double omega_rad_s, double slip) {
  return (1.0 - slip) * radius_m * omega_rad_s;
}

}  // namespace core
}  // namespace fedem_terramechanics
