// Hertz normal + Mindlin tangential contact with viscous damping and Coulomb friction.
//
// The one contact law of the package, used for sphere-sphere and sphere-surface contacts alike
// (a finite-element surface is a sphere of infinite radius: R* = R_sphere, m* = m_sphere).
// Equations (the LIGGGHTS / Chrono DEM-Engine form):
//   S_n = 2 E* sqrt(R* d),  S_t = 8 G* sqrt(R* d),  k_n = (4/3) E* sqrt(R* d)
//   F_n = max(0, k_n d - gamma_n v_n)                     [N], v_n > 0 when separating
//   xi_t += v_t dt (kept in the contact plane), F_t = -S_t xi_t - gamma_t v_t,
//   |F_t| <= mu F_n, xi_t shrunk to match when sliding.
// Restitution: gamma_n = f sqrt(S_n m*), the LIGGGHTS / Chrono form, whose damping factor
// f = -2 sqrt(5/6) beta(e) gives exactly e only if the normal force may pull at the end of a
// contact. Here it never pulls (cohesionless sand), which alone would raise e (0.1 -> 0.25): so f is
// found at set-up, by bisection on the dimensionless impact, as the factor that returns the requested
// e with the clamp in place. Hertz with this dashpot has a speed-independent e, so one factor serves
// every impact of the material pair (test_hertz_mindlin checks e over a range).
// Sign convention: n is the unit normal from body i to body j, v_rel = v_j - v_i at the contact
// point, and the returned force acts on j (i receives its negative).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "fedem_terramechanics/core/contact/contact_params.h"
#include "fedem_terramechanics/core/contact/contact_plane.h"
#include "fedem_terramechanics/core/contact/material.h"

namespace fedem_terramechanics {
namespace core {

/// Per material-pair constants of the law, computed once at set-up.
struct ContactLaw {
  double e_star_pa = 0.0;  ///< E* [Pa]
  double g_star_pa = 0.0;  ///< G* [Pa]
  double friction = 0.0;   ///< mu [-]
  double rolling_friction = 0.0;
  RollingModel rolling_model = RollingModel::kConstantTorque;
  double rolling_damping_ratio = 0.0;
  /// True when the law has the elastic-plastic rolling spring (which needs per-contact history).
  bool rollingSpring() const {
    return rolling_friction > 0.0 && rolling_model == RollingModel::kElasticPlastic;
  }
  DampingModel damping_model = DampingModel::kRestitution;
  double damping_factor = 0.0;            ///< f in gamma_n = f sqrt(S_n m*), for kRestitution [-]
  double tangential_damping_ratio = 0.0;  ///< gamma_t / gamma_n = sqrt(S_t / S_n) = sqrt(4 G* / E*)
  double normal_rate_per_s = 0.0;         ///< c_n for kMassProportionalRate
  double tangential_rate_per_s = 0.0;
  // The damping of the chosen model as gamma = root_damping sqrt(S_n m*) + mass_damping m* (one of
  // the two terms is zero), so that the kernel needs no branch on the model.
  double root_damping_n = 0.0, root_damping_t = 0.0, mass_damping_n = 0.0, mass_damping_t = 0.0;

  static ContactLaw make(const Material& a, const Material& b, const ContactPairParams& params);
};

/// beta = ln e / sqrt(ln^2 e + pi^2) (negative; 0 for e = 1).
inline double restitutionBeta(double restitution) {
  const double l = std::log(restitution);
  return l / std::sqrt(l * l + M_PI * M_PI);
}

/// Damping factor f (gamma_n = f sqrt(S_n m*)) for which a clamped Hertz impact rebounds with e.
double restitutionDampingFactor(double restitution);
/// Coefficient of restitution of a clamped Hertz impact with damping factor f (the inverse).
double clampedHertzRestitution(double damping_factor);

/// The Hertz normal stiffness k_n = (4/3) E* sqrt(R* d), from sqrt(R* d): the secant of F_n = k_n d
/// (the law's normal force) and the scale of the rolling spring's stiffness.
__attribute__((always_inline)) inline double hertzNormalStiffness(double e_star_pa, double sqrt_rd) {
  return (4.0 / 3.0) * e_star_pa * sqrt_rd;
}

/// Result of one evaluation: the force on j and the normal force magnitude.
struct ContactForce {
  Eigen::Vector3d force_on_j = Eigen::Vector3d::Zero();  ///< [N]
  double normal_force_n = 0.0;                           ///< |F_n| [N]
  bool sliding = false;
};

/// The law on plain numbers, free of branches so that a loop over a batch of contacts vectorises
/// (DemSystem's pair loop), in two halves that such a loop may run as two passes (each a shorter chain
/// of square roots and divisions); hertzMindlinKernel is the two in one, and evaluateHertzMindlin
/// below the same law on Eigen vectors. n = (nx, ny, nz) is the unit normal from i to j, v = v_j - v_i
/// at the contact point, s the tangential spring.
///
/// The first half: |F_n| = f_n, the tangential stiffness s_t, the trial spring p (s kept in the
/// current contact plane and stretched by this step's slip) and the trial tangential force g on j.
__attribute__((always_inline)) inline void hertzMindlinTrial(
    const ContactLaw& law, double r_eff_m, double m_eff_kg, double overlap_m, double nx, double ny, double nz,
    double vx, double vy, double vz, double sx, double sy, double sz, double dt_s, double& px, double& py,
    double& pz, double& gx, double& gy, double& gz, double& s_t, double& f_normal) {
  const double sqrt_rd = std::sqrt(r_eff_m * overlap_m);
  s_t = 8.0 * law.g_star_pa * sqrt_rd;
  const double k_n = hertzNormalStiffness(law.e_star_pa, sqrt_rd);
  // gamma = a sqrt(S_n m*) + b m*: the restitution form has b = 0, the mass-proportional form a = 0.
  const double root = std::sqrt(2.0 * law.e_star_pa * sqrt_rd * m_eff_kg);
  const double gamma_n = law.root_damping_n * root + law.mass_damping_n * m_eff_kg;
  const double gamma_t = law.root_damping_t * root + law.mass_damping_t * m_eff_kg;
  const double v_n = vx * nx + vy * ny + vz * nz;
  f_normal = std::max(k_n * overlap_m - gamma_n * v_n, 0.0);
  rotateIntoContactPlane(nx, ny, nz, sx, sy, sz, px, py, pz);
  const double tx = vx - v_n * nx, ty = vy - v_n * ny, tz = vz - v_n * nz;
  px = px + tx * dt_s;
  py = py + ty * dt_s;
  pz = pz + tz * dt_s;
  gx = -s_t * px - gamma_t * tx, gy = -s_t * py - gamma_t * ty, gz = -s_t * pz - gamma_t * tz;
}

/// The second half's test: g2 = |g|^2, and whether the trial force g exceeds mu F_n (the contact
/// slides). A loop over a batch may run this for all its contacts and hertzMindlinSlide for the sliding
/// ones only (its square root and divisions are most of the cap's cost, and most contacts stick).
__attribute__((always_inline)) inline bool hertzMindlinSlides(const ContactLaw& law, double f_n, double gx,
                                                              double gy, double gz, double& g2) {
  g2 = gx * gx + gy * gy + gz * gz;
  const double f_max = law.friction * f_n;
  return g2 > f_max * f_max;
}

/// A sliding contact's cap: the trial force g (|g|^2 = g2) cut to mu F_n, and the spring s that then
/// carries the whole friction force. (Keeping the damping part out of it, as LIGGGHTS does, lets the
/// stored spring point against the slip; when the contact then unloads, the trial force falls below
/// mu F_n and an oblique impact loses ~14 % of its Coulomb impulse.) A sticking contact keeps g, and
/// its trial spring p becomes s.
__attribute__((always_inline)) inline void hertzMindlinSlide(const ContactLaw& law, double f_n, double s_t,
                                                             double g2, double& gx, double& gy, double& gz,
                                                             double& sx, double& sy, double& sz) {
  const double cut = law.friction * f_n / std::sqrt(std::max(g2, 1e-300));
  gx *= cut;
  gy *= cut;
  gz *= cut;
  const double inv_st = 1.0 / std::max(s_t, 1e-300);
  sx = -gx * inv_st;
  sy = -gy * inv_st;
  sz = -gz * inv_st;
}

/// The second half: the trial force g capped at mu F_n, the spring s that remains, and the force on
/// j, f; returns true when the contact slides.
__attribute__((always_inline)) inline bool hertzMindlinCap(const ContactLaw& law, double nx, double ny,
                                                           double nz, double f_n, double s_t, double px,
                                                           double py, double pz, double gx, double gy,
                                                           double gz, double& sx, double& sy, double& sz,
                                                           double& fx, double& fy, double& fz) {
  double g2;
  const bool sliding = hertzMindlinSlides(law, f_n, gx, gy, gz, g2);
  sx = px;
  sy = py;
  sz = pz;
  if (sliding) hertzMindlinSlide(law, f_n, s_t, g2, gx, gy, gz, sx, sy, sz);
  fx = f_n * nx + gx;
  fy = f_n * ny + gy;
  fz = f_n * nz + gz;
  return sliding;
}

/// Both halves: s is updated in place; writes the force on j and |F_n|; returns true when the contact
/// slides.
__attribute__((always_inline)) inline bool hertzMindlinKernel(const ContactLaw& law, double r_eff_m,
                                                              double m_eff_kg, double overlap_m, double nx,
                                                              double ny, double nz, double vx, double vy,
                                                              double vz, double& sx, double& sy, double& sz,
                                                              double dt_s, double& fx, double& fy, double& fz,
                                                              double& f_normal) {
  double px, py, pz, gx, gy, gz, s_t;
  hertzMindlinTrial(law, r_eff_m, m_eff_kg, overlap_m, nx, ny, nz, vx, vy, vz, sx, sy, sz, dt_s, px, py, pz,
                    gx, gy, gz, s_t, f_normal);
  return hertzMindlinCap(law, nx, ny, nz, f_normal, s_t, px, py, pz, gx, gy, gz, sx, sy, sz, fx, fy, fz);
}

/// Elastic energy stored in a Hertz contact [J]: (8/15) E* sqrt(R*) overlap^(5/2), the work its normal
/// spring (k_n = (4/3) E* sqrt(R* overlap)) took to press it in.
inline double hertzElasticEnergy(double e_star_pa, double r_eff_m, double overlap_m) {
  return 8.0 / 15.0 * e_star_pa * std::sqrt(r_eff_m) * std::pow(overlap_m, 2.5);
}

/// Evaluates the law for one contact.
/// @param overlap_m      d > 0 [m]
/// @param normal         unit normal from i to j
/// @param v_rel          v_j - v_i at the contact point [m/s]
/// @param shear_m        tangential spring xi_t [m], per-contact history, updated in place
/// @param dt_s           time step [s]
inline ContactForce evaluateHertzMindlin(const ContactLaw& law, double r_eff_m, double m_eff_kg,
                                         double overlap_m, const Eigen::Vector3d& normal,
                                         const Eigen::Vector3d& v_rel, Eigen::Vector3d& shear_m,
                                         double dt_s) {
  ContactForce out;
  out.sliding =
      hertzMindlinKernel(law, r_eff_m, m_eff_kg, overlap_m, normal.x(), normal.y(), normal.z(), v_rel.x(),
                         v_rel.y(), v_rel.z(), shear_m.x(), shear_m.y(), shear_m.z(), dt_s,
                         out.force_on_j.x(), out.force_on_j.y(), out.force_on_j.z(), out.normal_force_n);
  return out;
}

}  // namespace core
}  // namespace fedem_terramechanics
