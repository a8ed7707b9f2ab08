// The spin mode of a grain in a force chain, and the largest explicit step that keeps it stable.
//
// A sphere held by z neighbours at overlap d (a close-packed grain under load, z = 12) turns against
// z tangential springs and dashpots (Mindlin S_t, gamma_t) and, with the elastic-plastic rolling
// model, z rolling springs and dashpots (k_r, c_r capped at kRollingStopShare I_rel / dt), all acting
// in the contact planes: for an isotropic neighbourhood the sum of (1 - n n^T) over the contacts is
// (2/3) z per axis. With the neighbours held, its spin theta obeys
//   I theta'' = -K theta - C theta',  K = (2/3) z (S_t a^2 + k_r),  C = (2/3) z (gamma_t a^2 + c_r),
// a = R - d/2 the lever arm, I = (2/5) m R^2. The explicit central-difference / velocity-Verlet step
// with the damping taken at the lagged velocity is stable while
//   dt w <= 2 (sqrt(1 + zeta^2) - zeta),  w = sqrt(K / I),  zeta = C / (2 I w)
// (Belytschko et al., "Nonlinear finite elements", section 6.3). The rotational damping is what
// makes this mode the first to fail: I is 2/5 of m R^2 and the tangential dashpots act at the arm,
// so the spin's damping rate C / I is five times the translational one and zeta near 1 cuts the
// undamped limit 2 / w by half. The free-impact limits (Rayleigh, Hertz) do not see it.
//
// Measured (test_spin_mode, a grain in an FCC dozen at 10-40 % overlap, E = 1e8 Pa, e = 0.3,
// mu 0.8, rolling spring mu_r 0.8): this limit is 1.62-1.77e-5 s; the spin decays at 1.6e-5 s and
// grows at 2e-5 s at every overlap; with sliding friction alone it is 1.98e-5 s at 20-30 % overlap
// and 2.06-2.15e-5 s at 10 and 40 %, and at 2e-5 s the spin grows at 25 % and decays at 10 and 40 %.
// The constant-torque rolling model has no spring: its spin chatters at steps this limit allows
// (measured, not predicted here).
#pragma once

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"

namespace fedem_terramechanics {
namespace core {

/// Neighbours of a grain in a force chain: close packing.
constexpr int kForceChainContacts = 12;

/// The largest stable step for the spin of a sphere of `radius_m` and `density_kg_m3` held by
/// `contacts` like spheres at `overlap_fraction` of its radius, under the sphere-sphere `law` [s].
double forceChainSpinStep(const ContactLaw& law, double radius_m, double density_kg_m3,
                          double overlap_fraction, int contacts = kForceChainContacts);

/// The smallest of forceChainSpinStep over overlaps from 1 % of the radius up to
/// `max_overlap_fraction` (the overlap guard: deeper contacts stop the run anyway) [s].
double forceChainSpinStepUpTo(const ContactLaw& law, double radius_m, double density_kg_m3,
                              double max_overlap_fraction, int contacts = kForceChainContacts);

}  // namespace core
}  // namespace fedem_terramechanics
