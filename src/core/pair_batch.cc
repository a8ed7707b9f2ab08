#include "fedem_terramechanics/core/pair_batch.h"

#include <algorithm>
#include <cmath>

namespace fedem_terramechanics {
namespace core {
namespace {

enum Rolling { kNoRolling, kConstantTorque, kSpring };

template <Rolling kRolling>
void evaluate(const ContactLaw& law, const Particles& p, double dt, PairBatch& b, Eigen::Vector3d* shear,
              Eigen::Vector3d* rolling) {
  // Raw views of the particle arrays (Eigen's 3-vectors are three packed doubles).
  const double* __restrict v = p.velocity.data()->data();
  const double* __restrict w = p.angular_velocity.data()->data();
  const double* __restrict rad = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  double* __restrict s = shear->data();
  double* __restrict rs = kRolling == kSpring ? rolling->data() : nullptr;
  const int* __restrict bi = b.i.data();
  const int* __restrict bj = b.j.data();
  const int* __restrict bk = b.entry.data();
  const double* __restrict x = p.position.data()->data();
  double* __restrict fx = b.fx.data(), * __restrict fy = b.fy.data(), * __restrict fz = b.fz.data();
  double* __restrict cx = b.cx.data(), * __restrict cy = b.cy.data(), * __restrict cz = b.cz.data();
  double* __restrict arm_i = b.arm_i.data(), * __restrict arm_j = b.arm_j.data();
  double* __restrict mx = b.mx.data(), * __restrict my = b.my.data(), * __restrict mz = b.mz.data();
  double* __restrict fnorm = b.normal_force.data(), * __restrict reff = b.r_eff.data();
  double* __restrict ofrac = b.overlap_frac.data();
  const int n = int(b.size);
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const int i = bi[c], j = bj[c], k = bk[c];
    const double ri = rad[i], rj = rad[j], reach = ri + rj;
    const double ddx = x[3 * j] - x[3 * i], ddy = x[3 * j + 1] - x[3 * i + 1],
                 ddz = x[3 * j + 2] - x[3 * i + 2];
    const double dist = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
    const double inv_dist = 1.0 / dist;
    const double nx = ddx * inv_dist, ny = ddy * inv_dist, nz = ddz * inv_dist;
    const double overlap = reach - dist;
    const double mi = mass[i], mj = mass[j];
    const double q = 1.0 / (reach * (mi + mj));  // one division for R* and m*
    const double r_eff = ri * rj * (mi + mj) * q, m_eff = mi * mj * reach * q;
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    // v_rel = v_j + w_j x r_j - v_i - w_i x r_i with r_i = a_i n, r_j = -a_j n.
    const double ux = aj * w[3 * j] + ai * w[3 * i], uy = aj * w[3 * j + 1] + ai * w[3 * i + 1],
                 uz = aj * w[3 * j + 2] + ai * w[3 * i + 2];
    const double vx = v[3 * j] - v[3 * i] - (uy * nz - uz * ny);
    const double vy = v[3 * j + 1] - v[3 * i + 1] - (uz * nx - ux * nz);
    const double vz = v[3 * j + 2] - v[3 * i + 2] - (ux * ny - uy * nx);
    double sx = s[3 * k], sy = s[3 * k + 1], sz = s[3 * k + 2];
    double gx, gy, gz, f_n;
    hertzMindlinKernel(law, r_eff, m_eff, overlap, nx, ny, nz, vx, vy, vz, sx, sy, sz, dt, gx, gy, gz, f_n);
    s[3 * k] = sx;
    s[3 * k + 1] = sy;
    s[3 * k + 2] = sz;
    fx[c] = gx;
    fy[c] = gy;
    fz[c] = gz;
    cx[c] = ny * gz - nz * gy;
    cy[c] = nz * gx - nx * gz;
    cz[c] = nx * gy - ny * gx;
    arm_i[c] = ai;
    arm_j[c] = aj;
    fnorm[c] = f_n;
    reff[c] = r_eff;
    ofrac[c] = overlap / std::min(ri, rj);
    if (kRolling == kSpring) {
      const double k_n = (4.0 / 3.0) * law.e_star_pa * std::sqrt(r_eff * overlap);
      const double i_r = rollingInertia(inertia[i], mi, ri, inertia[j], mj, rj);
      double qx = rs[3 * k], qy = rs[3 * k + 1], qz = rs[3 * k + 2];
      double tx, ty, tz;
      const double c_max = kRollingStopShare / (dt * (1.0 / inertia[i] + 1.0 / inertia[j]));
      elasticPlasticRollingKernel(law.rolling_friction, law.rolling_damping_ratio, r_eff, k_n, f_n, i_r,
                                  c_max, nx, ny, nz, w[3 * i] - w[3 * j], w[3 * i + 1] - w[3 * j + 1],
                                  w[3 * i + 2] - w[3 * j + 2], qx, qy, qz, dt, tx, ty, tz);
      rs[3 * k] = qx;
      rs[3 * k + 1] = qy;
      rs[3 * k + 2] = qz;
      mx[c] = tx;
      my[c] = ty;
      mz[c] = tz;
    }
    if (kRolling == kConstantTorque) {
      // M_r = -min(mu_r R* F_n, share |w_rel| / (dt (1/I_i + 1/I_j))) w_rel / |w_rel| on i, w_rel = w_i -
      // w_j.
      const double ex = w[3 * i] - w[3 * j], ey = w[3 * i + 1] - w[3 * j + 1],
                   ez = w[3 * i + 2] - w[3 * j + 2];
      const double spin = std::sqrt(ex * ex + ey * ey + ez * ez);
      const double stop = kRollingStopShare * spin / (dt * (1.0 / inertia[i] + 1.0 / inertia[j]));
      const double m = std::min(law.rolling_friction * r_eff * f_n, stop);
      const double scale = spin < 1e-12 ? 0.0 : -m / std::max(spin, 1e-12);
      mx[c] = scale * ex;
      my[c] = scale * ey;
      mz[c] = scale * ez;
    }
  }
}

}  // namespace

void PairBatch::reserve(std::size_t n) {
  if (i.size() >= n) return;
  for (auto* a : {&i, &j, &entry}) a->resize(n);
  for (auto* a :
       {&fx, &fy, &fz, &cx, &cy, &cz, &arm_i, &arm_j, &mx, &my, &mz, &normal_force, &r_eff, &overlap_frac})
    a->resize(n);
}

void evaluatePairBatch(const ContactLaw& law, const Particles& p, double dt_s, PairBatch& batch,
                       Eigen::Vector3d* shear, Eigen::Vector3d* rolling) {
  if (law.rollingSpring())
    evaluate<kSpring>(law, p, dt_s, batch, shear, rolling);
  else if (law.rolling_friction > 0.0)
    evaluate<kConstantTorque>(law, p, dt_s, batch, shear, rolling);
  else
    evaluate<kNoRolling>(law, p, dt_s, batch, shear, rolling);
}

}  // namespace core
}  // namespace fedem_terramechanics
