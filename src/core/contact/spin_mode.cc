#include "fedem_terramechanics/core/contact/spin_mode.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/contact/rolling_resistance.h"

namespace fedem_terramechanics {
namespace core {

namespace {
// Damped explicit stability at step dt.
bool stable(double dt, double k, double c, double inertia) {
  const double w = std::sqrt(k / inertia), zeta = c / (2.0 * inertia * w);
  return dt * w <= 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta);
}
}  // namespace

double forceChainSpinStep(const ContactLaw& law, double r, double rho, double overlap_fraction,
                          int contacts) {
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * m * r * r;
  const double r_eff = 0.5 * r, m_eff = 0.5 * m, d = overlap_fraction * r;
  const double sqrt_rd = std::sqrt(r_eff * d);
  const double s_t = 8.0 * law.g_star_pa * sqrt_rd, k_n = hertzNormalStiffness(law.e_star_pa, sqrt_rd);
  const double root = std::sqrt(2.0 * law.e_star_pa * sqrt_rd * m_eff);
  const double gamma_t = law.root_damping_t * root + law.mass_damping_t * m_eff;
  const double arm = r - 0.5 * d, plane = 2.0 / 3.0 * contacts;
  double k = plane * s_t * arm * arm;
  const double c = plane * gamma_t * arm * arm;
  double k_r = 0.0, c_r = 0.0;
  if (law.rollingSpring()) {
    k_r = 2.25 * law.rolling_friction * law.rolling_friction * r_eff * r_eff * k_n;
    c_r = law.rolling_damping_ratio * 2.0 * std::sqrt(rollingInertia(inertia, m, r, inertia, m, r) * k_r);
    k += plane * k_r;
  }
  // The rolling dashpot's cap depends on the step: bisect (stability is monotone in dt).
  const double i_rel = 0.5 * inertia;
  double lo = 0.0, hi = 2.0 * std::sqrt(inertia / k);  // the undamped limit bounds the damped one
  for (int it = 0; it < 60; ++it) {
    const double dt = 0.5 * (lo + hi);
    const double damping = c + plane * std::min(c_r, kRollingStopShare * i_rel / dt);
    (stable(dt, k, damping, inertia) ? lo : hi) = dt;
  }
  return lo;
}

double forceChainSpinStepUpTo(const ContactLaw& law, double r, double rho, double max_overlap, int contacts) {
  double worst = INFINITY;
  const double top = std::max(0.01, std::min(max_overlap, 0.9));
  for (int i = 0; i <= 60; ++i) {
    const double overlap = 0.01 + (top - 0.01) * i / 60.0;
    worst = std::min(worst, forceChainSpinStep(law, r, rho, overlap, contacts));
  }
  return worst;
}

}  // namespace core
}  // namespace fedem_terramechanics
