#include "fedem_terramechanics/core/pair_batch.h"

#include <algorithm>
#include <cmath>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define FEDEM_GATHER_AVX512 1
#endif

namespace fedem_terramechanics {
namespace core {
namespace {

enum Rolling { kNoRolling, kConstantTorque, kSpring };

// Every input of the law for each pair of the batch, into the batch's contiguous arrays: the law's
// loop then reads and writes nothing by index, and vectorises on any vector unit (an indexed read
// needs a gather, an indexed write a scatter: AVX2 has no scatter, and GCC's tuning for some cores
// will not use their gathers, which left the loop scalar there).
template <Rolling kRolling>
void pack(const Particles& p, PairBatch& b, const Eigen::Vector3d* shear, const Eigen::Vector3d* rolling) {
  const double* __restrict v = p.velocity.data()->data();
  const double* __restrict w = p.angular_velocity.data()->data();
  const double* __restrict rad = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  const double* __restrict s = shear->data();
  const double* __restrict rs = kRolling == kSpring ? rolling->data() : nullptr;
  const int* __restrict bi = b.i.data();
  const int* __restrict bj = b.j.data();
  const int* __restrict bk = b.entry.data();
  PairBatch::Inputs& in = b.in;
  const Eigen::Vector3d* force = p.force.data();
  const Eigen::Vector3d* torque = p.torque.data();
  const int n = int(b.size);
  for (int c = 0; c < n; ++c) {
    const int i = bi[c], j = bj[c], k = bk[c];
    // The forces and torques of j are added to once the batch is evaluated: fetched now, they are
    // in cache by then (the pair's neighbour is a random access).
    __builtin_prefetch(force + j, 1);
    __builtin_prefetch(torque + j, 1);
    in.dvx[c] = v[3 * j] - v[3 * i];
    in.dvy[c] = v[3 * j + 1] - v[3 * i + 1];
    in.dvz[c] = v[3 * j + 2] - v[3 * i + 2];
    in.wix[c] = w[3 * i];
    in.wiy[c] = w[3 * i + 1];
    in.wiz[c] = w[3 * i + 2];
    in.wjx[c] = w[3 * j];
    in.wjy[c] = w[3 * j + 1];
    in.wjz[c] = w[3 * j + 2];
    in.ri[c] = rad[i];
    in.rj[c] = rad[j];
    in.mi[c] = mass[i];
    in.mj[c] = mass[j];
    in.sx[c] = s[3 * k];
    in.sy[c] = s[3 * k + 1];
    in.sz[c] = s[3 * k + 2];
    if (kRolling != kNoRolling) {
      in.ii[c] = inertia[i];
      in.ij[c] = inertia[j];
    }
    if (kRolling == kSpring) {
      in.qx[c] = rs[3 * k];
      in.qy[c] = rs[3 * k + 1];
      in.qz[c] = rs[3 * k + 2];
    }
  }
}

// The batch's copy of a spring (per pair) back to the spring's entry.
void unpackSprings(const PairBatch& b, const double* x, const double* y, const double* z,
                   Eigen::Vector3d* springs) {
  const int* __restrict bk = b.entry.data();
  double* __restrict s = springs->data();
  for (std::size_t c = 0; c < b.size; ++c) {
    const int k = bk[c];
    s[3 * k] = x[c];
    s[3 * k + 1] = y[c];
    s[3 * k + 2] = z[c];
  }
}

template <Rolling kRolling>
void evaluate(const ContactLaw& law, const Particles& p, double dt, PairBatch& b, Eigen::Vector3d* shear,
              Eigen::Vector3d* rolling) {
  pack<kRolling>(p, b, shear, rolling);
  PairBatch::Inputs& in = b.in;
  const double* __restrict dvx = in.dvx.data(), * __restrict dvy = in.dvy.data(), * __restrict dvz = in.dvz.data();
  const double* __restrict wix = in.wix.data(), * __restrict wiy = in.wiy.data(), * __restrict wiz = in.wiz.data();
  const double* __restrict wjx = in.wjx.data(), * __restrict wjy = in.wjy.data(), * __restrict wjz = in.wjz.data();
  const double* __restrict rad_i = in.ri.data(), * __restrict rad_j = in.rj.data();
  const double* __restrict mass_i = in.mi.data(), * __restrict mass_j = in.mj.data();
  const double* __restrict inertia_i = in.ii.data(), * __restrict inertia_j = in.ij.data();
  double* __restrict ssx = in.sx.data(), * __restrict ssy = in.sy.data(), * __restrict ssz = in.sz.data();
  double* __restrict rqx = in.qx.data(), * __restrict rqy = in.qy.data(), * __restrict rqz = in.qz.data();
  const double* __restrict bdx = b.dx.data(), * __restrict bdy = b.dy.data(), * __restrict bdz = b.dz.data();
  double* __restrict fx = b.fx.data(), * __restrict fy = b.fy.data(), * __restrict fz = b.fz.data();
  double* __restrict cx = b.cx.data(), * __restrict cy = b.cy.data(), * __restrict cz = b.cz.data();
  double* __restrict arm_i = b.arm_i.data(), * __restrict arm_j = b.arm_j.data();
  double* __restrict mx = b.mx.data(), * __restrict my = b.my.data(), * __restrict mz = b.mz.data();
  double* __restrict fnorm = b.normal_force.data(), * __restrict reff = b.r_eff.data();
  double* __restrict ofrac = b.overlap_frac.data();
  const int n = int(b.size);
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const double ri = rad_i[c], rj = rad_j[c], reach = ri + rj;
    const double ddx = bdx[c], ddy = bdy[c], ddz = bdz[c];
    const double dist = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
    const double inv_dist = 1.0 / dist;
    const double nx = ddx * inv_dist, ny = ddy * inv_dist, nz = ddz * inv_dist;
    const double overlap = reach - dist;
    const double mi = mass_i[c], mj = mass_j[c];
    const double q = 1.0 / (reach * (mi + mj));  // one division for R* and m*
    const double r_eff = ri * rj * (mi + mj) * q, m_eff = mi * mj * reach * q;
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    // v_rel = v_j + w_j x r_j - v_i - w_i x r_i with r_i = a_i n, r_j = -a_j n.
    const double ux = aj * wjx[c] + ai * wix[c], uy = aj * wjy[c] + ai * wiy[c],
                 uz = aj * wjz[c] + ai * wiz[c];
    const double vx = dvx[c] - (uy * nz - uz * ny);
    const double vy = dvy[c] - (uz * nx - ux * nz);
    const double vz = dvz[c] - (ux * ny - uy * nx);
    double sx = ssx[c], sy = ssy[c], sz = ssz[c];
    double gx, gy, gz, f_n;
    hertzMindlinKernel(law, r_eff, m_eff, overlap, nx, ny, nz, vx, vy, vz, sx, sy, sz, dt, gx, gy, gz, f_n);
    ssx[c] = sx;
    ssy[c] = sy;
    ssz[c] = sz;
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
      const double i_r = rollingInertia(inertia_i[c], mi, ri, inertia_j[c], mj, rj);
      double qx = rqx[c], qy = rqy[c], qz = rqz[c];
      double tx, ty, tz;
      const double c_max = kRollingStopShare / (dt * (1.0 / inertia_i[c] + 1.0 / inertia_j[c]));
      elasticPlasticRollingKernel(law.rolling_friction, law.rolling_damping_ratio, r_eff, k_n, f_n, i_r,
                                  c_max, nx, ny, nz, wix[c] - wjx[c], wiy[c] - wjy[c], wiz[c] - wjz[c], qx,
                                  qy, qz, dt, tx, ty, tz);
      rqx[c] = qx;
      rqy[c] = qy;
      rqz[c] = qz;
      mx[c] = tx;
      my[c] = ty;
      mz[c] = tz;
    }
    if (kRolling == kConstantTorque) {
      // M_r = -min(mu_r R* F_n, share |w_rel| / (dt (1/I_i + 1/I_j))) w_rel / |w_rel| on i, w_rel = w_i -
      // w_j.
      const double ex = wix[c] - wjx[c], ey = wiy[c] - wjy[c], ez = wiz[c] - wjz[c];
      const double spin = std::sqrt(ex * ex + ey * ey + ez * ez);
      const double stop = kRollingStopShare * spin / (dt * (1.0 / inertia_i[c] + 1.0 / inertia_j[c]));
      const double m = std::min(law.rolling_friction * r_eff * f_n, stop);
      const double scale = spin < 1e-12 ? 0.0 : -m / std::max(spin, 1e-12);
      mx[c] = scale * ex;
      my[c] = scale * ey;
      mz[c] = scale * ez;
    }
  }
  // The springs back to their entries.
  unpackSprings(b, ssx, ssy, ssz, shear);
  if (kRolling == kSpring) unpackSprings(b, rqx, rqy, rqz, rolling);
}

}  // namespace

#ifdef FEDEM_GATHER_AVX512
// GCC 12 takes the gather intrinsics' unused pass-through operand for an uninitialised read: silenced
// for this function only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
std::size_t gatherTouchingPairs(const int* owners, const int* neighbours, int k0, int k1, const Particles& p,
                                const std::uint8_t* active, PairBatch& b, int* opened) {
  const double* __restrict x = p.position.data()->data();
  const double* __restrict rad = p.radius.data();
  int* __restrict bi = b.i.data();
  int* __restrict bj = b.j.data();
  int* __restrict bk = b.entry.data();
  double* __restrict bdx = b.dx.data(), * __restrict bdy = b.dy.data(), * __restrict bdz = b.dz.data();
  std::size_t c = b.size, n_opened = 0;
  int k = k0;
#ifdef FEDEM_GATHER_AVX512
  if (!active) {
    // Eight entries at a time: gather, test, and compress the touching ones to the front of a
    // register, stored whole (a compress straight to memory is slow on some cores).
    const __m256i three = _mm256_set1_epi32(3);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    for (; k + 8 <= k1; k += 8) {
      const __m256i i8 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(owners + k));
      const __m256i j8 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(neighbours + k));
      const __m256i i3 = _mm256_mullo_epi32(i8, three), j3 = _mm256_mullo_epi32(j8, three);
      const __m512d dx = _mm512_sub_pd(_mm512_i32gather_pd(j3, x, 8), _mm512_i32gather_pd(i3, x, 8));
      const __m512d dy = _mm512_sub_pd(_mm512_i32gather_pd(j3, x + 1, 8), _mm512_i32gather_pd(i3, x + 1, 8));
      const __m512d dz = _mm512_sub_pd(_mm512_i32gather_pd(j3, x + 2, 8), _mm512_i32gather_pd(i3, x + 2, 8));
      const __m512d reach = _mm512_add_pd(_mm512_i32gather_pd(i8, rad, 8), _mm512_i32gather_pd(j8, rad, 8));
      // dx dx + dy dy + dz dz as GCC contracts it on a machine with FMA (test_pair_batch checks the two
      // agree on pairs within ulps of touching).
      const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
      const __mmask8 touch = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
      const __m256i k8 = _mm256_add_epi32(_mm256_set1_epi32(k), lane);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(bi + c), _mm256_maskz_compress_epi32(touch, i8));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(bj + c), _mm256_maskz_compress_epi32(touch, j8));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(bk + c), _mm256_maskz_compress_epi32(touch, k8));
      _mm512_storeu_pd(bdx + c, _mm512_maskz_compress_pd(touch, dx));
      _mm512_storeu_pd(bdy + c, _mm512_maskz_compress_pd(touch, dy));
      _mm512_storeu_pd(bdz + c, _mm512_maskz_compress_pd(touch, dz));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(opened + n_opened),
                          _mm256_maskz_compress_epi32(__mmask8(~touch), k8));
      const int kept = __builtin_popcount(unsigned(touch));
      c += std::size_t(kept);
      n_opened += std::size_t(8 - kept);
    }
  }
#endif
  // One entry at a time: every pair is written to the next slot, and the slot advances only for a
  // pair that touches; the pairs that do not touch are noted the same way. The held flags are read
  // before the positions, so that a pair of two held spheres costs two bytes.
  for (; k < k1; ++k) {
    const int i = owners[k], j = neighbours[k];
    if (active && !active[i] && !active[j]) continue;
    const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
    const double reach = rad[i] + rad[j];
    const int touch = dx * dx + dy * dy + dz * dz < reach * reach;  // (as the compiler contracts it)
    bi[c] = i;
    bj[c] = j;
    bk[c] = k;
    bdx[c] = dx;
    bdy[c] = dy;
    bdz[c] = dz;
    c += std::size_t(touch);
    opened[n_opened] = k;
    n_opened += std::size_t(1 - touch);
  }
  b.size = c;
  return n_opened;
}
#ifdef FEDEM_GATHER_AVX512
#pragma GCC diagnostic pop
#endif

void PairBatch::reserve(std::size_t n) {
  if (i.size() >= n) return;
  for (auto* a : {&i, &j, &entry}) a->resize(n);
  for (auto* a :
       {&dx,     &dy,     &dz,     &fx,     &fy,           &fz,     &cx,           &cy,     &cz,     &arm_i,
        &arm_j,  &mx,     &my,     &mz,     &normal_force, &r_eff,  &overlap_frac, &in.dvx, &in.dvy, &in.dvz,
        &in.wix, &in.wiy, &in.wiz, &in.wjx, &in.wjy,       &in.wjz, &in.ri,        &in.rj,  &in.mi,  &in.mj,
        &in.ii,  &in.ij,  &in.sx,  &in.sy,  &in.sz,        &in.qx,  &in.qy,        &in.qz})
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
