// The contact law at a sphere touching a finite-element surface: the Hertz-Mindlin force
// (hertz_mindlin.h) and the rolling resistance (rolling_resistance.h), with the surface as body i of
// the law, a sphere of infinite radius and inertia (R* = R_sphere, m* = m_sphere, I_r = I + m R^2).
// The sphere-sphere law is the same law, batched (dem/pair_batch.h); the two differ only in geometry.
#pragma once

#include <Eigen/Core>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"
#include "fedem_terramechanics/core/contact/rolling_resistance.h"

namespace fedem_terramechanics {
namespace core {

/// What the law gives at one sphere-surface contact.
struct SurfaceContactForce {
  ContactForce law;  ///< the force on the sphere, |F_n|, whether it slides
  /// The rolling-resistance torque on the surface (the sphere receives its negative); zero without
  /// rolling friction.
  Eigen::Vector3d rolling_on_surface = Eigen::Vector3d::Zero();
};

/// The law for a sphere (radius, mass, inertia) pressed `overlap_m` into a surface along `normal`
/// (from the surface into the sphere), v_rel the sphere's velocity relative to the surface at the
/// contact point and w_rel = w_surface - w_sphere; the springs (the tangential one and, with the
/// elastic-plastic rolling model, the rolling one) are the contact's history, updated in place.
inline SurfaceContactForce evaluateSurfaceContact(const ContactLaw& law, double radius_m, double mass_kg,
                                                  double inertia_kg_m2, double overlap_m,
                                                  const Eigen::Vector3d& normal, const Eigen::Vector3d& v_rel,
                                                  const Eigen::Vector3d& w_rel, Eigen::Vector3d& shear_m,
                                                  Eigen::Vector3d& rolling_nm, double dt_s) {
  SurfaceContactForce out;
  out.law = evaluateHertzMindlin(law, radius_m, mass_kg, overlap_m, normal, v_rel, shear_m, dt_s);
  if (law.rolling_friction <= 0.0) return out;
  if (law.rollingSpring()) {
    const double k_n = hertzNormalStiffness(law.e_star_pa, std::sqrt(radius_m * overlap_m));
    const double i_r = inertia_kg_m2 + mass_kg * radius_m * radius_m;
    out.rolling_on_surface = elasticPlasticRollingTorque(
        law.rolling_friction, law.rolling_damping_ratio, radius_m, k_n, out.law.normal_force_n, i_r,
        kRollingStopShare * inertia_kg_m2 / dt_s, normal, w_rel, rolling_nm, dt_s);
  } else {
    out.rolling_on_surface =
        rollingResistanceTorque(law.rolling_friction, radius_m, out.law.normal_force_n, w_rel,
                                SpinStop{kRollingStopShare * inertia_kg_m2, dt_s});
  }
  return out;
}

}  // namespace core
}  // namespace fedem_terramechanics
