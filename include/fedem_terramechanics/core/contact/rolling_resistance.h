// Rolling resistance: the torque a contact puts against the relative rolling of its two bodies, in
// one of two forms (Ai, Chen, Rotter & Ooi 2011, "Assessment of rolling
// resistance models in discrete element simulations", their models A and C):
//
// - constant directional torque (kConstantTorque): M_r = -mu_r R* F_n w_rel / |w_rel| while the
//   bodies roll relative to each other. It has no state, so it cannot hold a sphere still: at rest
//   it must be capped (below) or it chatters, and a static heap leans on sliding friction alone.
// - elastic-plastic spring-dashpot (kElasticPlastic, LIGGGHTS' epsd): a rolling spring per contact,
//   M_k += -k_r w_roll dt with k_r = 2.25 mu_r^2 R*^2 k_n (k_n = (4/3) E* sqrt(R* d), the Hertz
//   secant stiffness), |M_k| <= mu_r R* F_n (full mobilisation), plus a dashpot
//   M_d = -eta_r 2 sqrt(I_r k_r) w_roll while the spring is below its limit, with
//   I_r = 1 / (1 / (I_i + m_i R_i^2) + 1 / (I_j + m_j R_j^2)). The spring is history, kept in the
//   contact plane as the contact rotates (like the Mindlin spring), so a sphere held by rolling
//   resistance stays put under a torque below mu_r R* F_n. The dashpot acts on the spins (inertia
//   I, not I_r), explicitly: a sphere's dashpots together must not stop its relative spin in less
//   than a step, or the spin flips and grows (a grain in a force chain has a dozen contacts). So each
//   contact's coefficient is capped at kRollingStopShare I_rel / dt, I_rel = 1 / (1 / I_i + 1 / I_j).
//   The cap alone does not make every step stable: core/contact/spin_mode.h computes (and test_spin_mode
//   measures) the step at which a grain held by twelve neighbours keeps its spin down.
//
// w_rel = w_i - w_j, and w_roll is its part in the contact plane (the twist about the normal is not
// resisted). Torques are those on i; j receives their negative. A finite-element surface is body i
// with its own angular velocity (a sphere carried round by the wheel does not roll on it).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/contact/contact_plane.h"

namespace fedem_terramechanics {
namespace core {

/// The share of the spin-stopping torque one contact's constant directional torque may take. A
/// sphere has many contacts and each one capped at the whole stopping torque together reverse its
/// spin: with sliding and rolling friction (0.8 / 0.5) a resting bed then crept upward, its potential
/// energy rising (3e-4 J in 0.5 s for 1557 spheres) until the energy guard stopped a 93k-sphere
/// consolidation. With the share at most 1 / (number of contacts) the caps cannot overshoot; twelve
/// covers the coordination of a dense bed of 5-7 mm spheres (test_dem_physics checks that such a bed
/// sinks). The elastic-plastic model needs no cap.
constexpr double kRollingStopShare = 1.0 / 12.0;

/// The cap on the constant directional torque, as the torque that stops a relative spin w in one
/// step: share |w| / per, with per = dt (1 / I_i + 1 / I_j) for two spheres, and share = kRollingStopShare
/// I / per' with per' = dt for a sphere on a surface (whose inertia is infinite). The default caps
/// nothing.
struct SpinStop {
  double share = INFINITY;  ///< [N m s] (times |w| [rad/s], over per)
  double per = 1.0;         ///< [-]
};

/// Constant directional torque rolling resistance on plain numbers (branch-free, for the batched pair
/// loop): M_r = -min(mu_r R* F_n, stop.share |w| / stop.per) w / |w| on i, w = w_i - w_j [rad/s] and
/// spin = |w| (as the caller's vectors compute it), written to t [N m] (j receives its negative). The
/// cap makes the torque bring w to zero near rest instead of reversing it every step (the constant
/// torque otherwise chatters and a resting bed creeps).
__attribute__((always_inline)) inline void constantTorqueRollingKernel(double mu_r, double r_eff_m,
                                                                       double f_normal, SpinStop stop,
                                                                       double spin, double wx, double wy,
                                                                       double wz, double& tx, double& ty,
                                                                       double& tz) {
  const double cap = stop.share * spin / stop.per;
  const double m = std::min(mu_r * r_eff_m * f_normal, cap);
  const double scale = spin < 1e-12 ? 0.0 : -m / std::max(spin, 1e-12);
  tx = scale * wx;
  ty = scale * wy;
  tz = scale * wz;
}

/// The same on Eigen vectors: returns the torque on i [N m]; zero without rolling friction.
inline Eigen::Vector3d rollingResistanceTorque(double mu_r, double r_eff_m, double normal_force_n,
                                               const Eigen::Vector3d& omega_rel, SpinStop stop = {}) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  if (mu_r <= 0.0) return t;
  constantTorqueRollingKernel(mu_r, r_eff_m, normal_force_n, stop, omega_rel.norm(), omega_rel.x(),
                              omega_rel.y(), omega_rel.z(), t.x(), t.y(), t.z());
  return t;
}

/// The elastic-plastic spring-dashpot on plain numbers (branch-free, for the batched pair loop).
/// n: unit contact normal; w: w_i - w_j [rad/s]; s: the rolling spring torque [N m], updated in place;
/// k_n: (4/3) E* sqrt(R* d) [N/m]; i_r: the rolling inertia I_r [kg m^2]; c_max: the cap on the
/// dashpot's coefficient [N m s] (kRollingStopShare I_rel / dt); writes the torque on i.
__attribute__((always_inline)) inline void elasticPlasticRollingKernel(
    double mu_r, double damping_ratio, double r_eff_m, double k_n, double f_normal, double i_r, double c_max,
    double nx, double ny, double nz, double wx, double wy, double wz, double& sx, double& sy, double& sz,
    double dt_s, double& tx, double& ty, double& tz) {
  const double w_n = wx * nx + wy * ny + wz * nz;
  const double rx = wx - w_n * nx, ry = wy - w_n * ny, rz = wz - w_n * nz;  // w_roll
  double px, py, pz;
  rotateIntoContactPlane(nx, ny, nz, sx, sy, sz, px, py, pz);
  const double k_r = 2.25 * mu_r * mu_r * r_eff_m * r_eff_m * k_n;
  px = px - k_r * rx * dt_s;
  py = py - k_r * ry * dt_s;
  pz = pz - k_r * rz * dt_s;
  const double len2 = px * px + py * py + pz * pz;
  const double m_max = mu_r * r_eff_m * f_normal;
  const bool mobilised = len2 > m_max * m_max;
  const double cut = mobilised ? m_max / std::sqrt(std::max(len2, 1e-300)) : 1.0;
  sx = px * cut;
  sy = py * cut;
  sz = pz * cut;
  // The dashpot works only while the spring holds (Ai et al.'s f = 0 at full mobilisation).
  const double c_r = mobilised ? 0.0 : std::min(damping_ratio * 2.0 * std::sqrt(i_r * k_r), c_max);
  tx = sx - c_r * rx;
  ty = sy - c_r * ry;
  tz = sz - c_r * rz;
}

/// The same on Eigen vectors: returns the torque on i and updates `spring_nm`.
inline Eigen::Vector3d elasticPlasticRollingTorque(double mu_r, double damping_ratio, double r_eff_m,
                                                   double k_n, double normal_force_n, double i_r,
                                                   double c_max, const Eigen::Vector3d& normal,
                                                   const Eigen::Vector3d& omega_rel,
                                                   Eigen::Vector3d& spring_nm, double dt_s) {
  Eigen::Vector3d t;
  elasticPlasticRollingKernel(mu_r, damping_ratio, r_eff_m, k_n, normal_force_n, i_r, c_max, normal.x(),
                              normal.y(), normal.z(), omega_rel.x(), omega_rel.y(), omega_rel.z(),
                              spring_nm.x(), spring_nm.y(), spring_nm.z(), dt_s, t.x(), t.y(), t.z());
  return t;
}

/// I_r of a pair (Ai et al.): 1 / (1 / (I_i + m_i R_i^2) + 1 / (I_j + m_j R_j^2)); a surface is
/// body i with infinite inertia, so I_r = I_j + m_j R_j^2 there.
inline double rollingInertia(double inertia_i, double mass_i, double radius_i, double inertia_j,
                             double mass_j, double radius_j) {
  return 1.0 / (1.0 / (inertia_i + mass_i * radius_i * radius_i) +
                1.0 / (inertia_j + mass_j * radius_j * radius_j));
}

}  // namespace core
}  // namespace fedem_terramechanics
