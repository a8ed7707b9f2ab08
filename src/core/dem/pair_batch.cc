#include "fedem_terramechanics/core/dem/pair_batch.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define FEDEM_GATHER_AVX512 1
#elif defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define FEDEM_GATHER_AVX2 1
#endif

namespace fedem_terramechanics {
namespace core {
namespace {

enum Rolling { kNoRolling, kConstantTorque, kSpring };

// Every input of the law for the pairs [first, first + n) of the batch, into the block's rows.
template <Rolling kRolling>
void pack(const Particles& p, const PairBatch& b, std::size_t first, int n, PairBlock& in,
          const Eigen::Vector3d* shear, const Eigen::Vector3d* rolling) {
  const double* __restrict v = p.velocity.data()->data();
  const double* __restrict w = p.angular_velocity.data()->data();
  const double* __restrict rad = p.radius.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  const double* __restrict s = shear->data();
  const double* __restrict rs = kRolling == kSpring ? rolling->data() : nullptr;
  const int* __restrict bi = b.i.data() + first;
  const int* __restrict bj = b.j.data() + first;
  const int* __restrict bk = b.entry.data() + first;
  const Eigen::Vector3d* force = p.force.data();
  const Eigen::Vector3d* torque = p.torque.data();
  for (int c = 0; c < n; ++c) {
    // (Unsigned indices, which widen for free: int ones cost a sign extension each.)
    const std::size_t i = unsigned(bi[c]), j = unsigned(bj[c]), k = unsigned(bk[c]);
    const double* vi = v + 3 * i;
    const double* vj = v + 3 * j;
    const double* wi = w + 3 * i;
    const double* wj = w + 3 * j;
    const double* sk = s + 3 * k;
    // The forces and torques of j are added to once the block is evaluated: fetched now, they are
    // in cache by then (the pair's neighbour is a random access).
    __builtin_prefetch(force + j, 1);
    __builtin_prefetch(torque + j, 1);
    in.dvx[c] = vj[0] - vi[0];
    in.dvy[c] = vj[1] - vi[1];
    in.dvz[c] = vj[2] - vi[2];
    in.wix[c] = wi[0];
    in.wiy[c] = wi[1];
    in.wiz[c] = wi[2];
    in.wjx[c] = wj[0];
    in.wjy[c] = wj[1];
    in.wjz[c] = wj[2];
    in.ri[c] = rad[i];
    in.rj[c] = rad[j];
    in.mi[c] = mass[i];
    in.mj[c] = mass[j];
    in.sx[c] = sk[0];
    in.sy[c] = sk[1];
    in.sz[c] = sk[2];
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

// The block's copy of a spring (per pair) back to the spring's entry.
void unpackSprings(const int* __restrict entries, int n, const double* x, const double* y, const double* z,
                   Eigen::Vector3d* springs) {
  double* __restrict s = springs->data();
  for (int c = 0; c < n; ++c) {
    const int k = entries[c];
    s[3 * k] = x[c];
    s[3 * k + 1] = y[c];
    s[3 * k + 2] = z[c];
  }
}

// The contact's geometry for the block's pairs: the unit normal, the overlap, R*, m*, the torque arms,
// and the relative velocity at the contact point (into the rows of v_j - v_i).
__attribute__((always_inline)) inline void contactGeometry(const PairBatch& batch, std::size_t first, int n,
                                                           PairBlock& b) {
  const double* __restrict bdx = batch.dx.data() + first;  // (x_j - x_i: read where the gather put it)
  const double* __restrict bdy = batch.dy.data() + first;
  const double* __restrict bdz = batch.dz.data() + first;
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const double ri = b.ri[c], rj = b.rj[c], reach = ri + rj;
    const double ddx = bdx[c], ddy = bdy[c], ddz = bdz[c];
    const double dist = std::sqrt(ddx * ddx + ddy * ddy + ddz * ddz);
    const double inv_dist = 1.0 / dist;
    const double nx = ddx * inv_dist, ny = ddy * inv_dist, nz = ddz * inv_dist;
    const double overlap = reach - dist;
    const double mi = b.mi[c], mj = b.mj[c];
    const double q = 1.0 / (reach * (mi + mj));  // one division for R* and m*
    const double r_eff = ri * rj * (mi + mj) * q, m_eff = mi * mj * reach * q;
    const double ai = ri - 0.5 * overlap, aj = rj - 0.5 * overlap;
    // v_rel = v_j + w_j x r_j - v_i - w_i x r_i with r_i = a_i n, r_j = -a_j n.
    const double ux = aj * b.wjx[c] + ai * b.wix[c], uy = aj * b.wjy[c] + ai * b.wiy[c],
                 uz = aj * b.wjz[c] + ai * b.wiz[c];
    b.nx[c] = nx;  // (and the rows of v_j - v_i now hold v_rel)
    b.ny[c] = ny;
    b.nz[c] = nz;
    b.dvx[c] = b.dvx[c] - (uy * nz - uz * ny);
    b.dvy[c] = b.dvy[c] - (uz * nx - ux * nz);
    b.dvz[c] = b.dvz[c] - (ux * ny - uy * nx);
    b.overlap[c] = overlap;
    b.m_eff[c] = m_eff;
    b.r_eff[c] = r_eff;
    b.arm_i[c] = ai;
    b.arm_j[c] = aj;
  }
}

// The Coulomb cap: which contacts slide, tested for all, and the cut for those alone.
__attribute__((always_inline)) inline void coulombCap(const ContactLaw& law, int n, PairBlock& b) {
  // Which contacts slide is tested for all, and the cut (a square root and two
  // divisions, the costliest part of the cap) for those alone; a sticking contact keeps its trial
  // force, and its trial spring becomes the spring. (hertzMindlinCap, in steps.)
#pragma omp simd
  for (int c = 0; c < n; ++c)
    b.slides[c] = hertzMindlinSlides(law, b.f_n[c], b.fx[c], b.fy[c], b.fz[c], b.g2[c]);
  int n_sliding = 0;
  for (int c = 0; c < n; ++c) {
    b.sliding[n_sliding] = c;
    n_sliding += b.slides[c];
  }
  for (int q = 0; q < n_sliding; ++q) {
    const int c = b.sliding[q];
    hertzMindlinSlide(law, b.f_n[c], b.s_t[c], b.g2[c], b.fx[c], b.fy[c], b.fz[c], b.sx[c], b.sy[c], b.sz[c]);
  }
}

// The force on j, n x F, the overlap fraction and the rolling-resistance torque of the block's pairs.
template <Rolling kRolling>
__attribute__((always_inline)) inline void contactTorques(const ContactLaw& law, double dt, int n,
                                                          PairBlock& b) {
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const double ri = b.ri[c], rj = b.rj[c];
    const double nx = b.nx[c], ny = b.ny[c], nz = b.nz[c];
    const double overlap = b.overlap[c], r_eff = b.r_eff[c], f_n = b.f_n[c];
    const double mi = b.mi[c], mj = b.mj[c];
    b.fx[c] = f_n * nx + b.fx[c];  // the force on j: F_n n plus the capped tangential force
    b.fy[c] = f_n * ny + b.fy[c];
    b.fz[c] = f_n * nz + b.fz[c];
    const double fx = b.fx[c], fy = b.fy[c], fz = b.fz[c];
    b.cx[c] = ny * fz - nz * fy;
    b.cy[c] = nz * fx - nx * fz;
    b.cz[c] = nx * fy - ny * fx;
    b.overlap_frac[c] = overlap / std::min(ri, rj);
    if (kRolling == kSpring) {
      const double k_n = hertzNormalStiffness(law.e_star_pa, std::sqrt(r_eff * overlap));
      const double i_r = rollingInertia(b.ii[c], mi, ri, b.ij[c], mj, rj);
      double qx = b.qx[c], qy = b.qy[c], qz = b.qz[c];
      double tx, ty, tz;
      const double c_max = kRollingStopShare / (dt * (1.0 / b.ii[c] + 1.0 / b.ij[c]));
      elasticPlasticRollingKernel(law.rolling_friction, law.rolling_damping_ratio, r_eff, k_n, f_n, i_r,
                                  c_max, nx, ny, nz, b.wix[c] - b.wjx[c], b.wiy[c] - b.wjy[c],
                                  b.wiz[c] - b.wjz[c], qx, qy, qz, dt, tx, ty, tz);
      b.qx[c] = qx;
      b.qy[c] = qy;
      b.qz[c] = qz;
      b.mx[c] = tx;
      b.my[c] = ty;
      b.mz[c] = tz;
    }
    if (kRolling == kConstantTorque) {
      const SpinStop stop{kRollingStopShare, dt * (1.0 / b.ii[c] + 1.0 / b.ij[c])};
      const double ex = b.wix[c] - b.wjx[c], ey = b.wiy[c] - b.wjy[c], ez = b.wiz[c] - b.wjz[c];
      double tx, ty, tz;
      constantTorqueRollingKernel(law.rolling_friction, r_eff, f_n, stop,
                                  std::sqrt(ex * ex + ey * ey + ez * ez), ex, ey, ez, tx, ty, tz);
      b.mx[c] = tx;
      b.my[c] = ty;
      b.mz[c] = tz;
    }
  }
}

// (The steps are always inlined, so that the block's loops compile as the one function they were.)
template <Rolling kRolling>
void evaluate(const ContactLaw& law, const Particles& p, double dt, const PairBatch& batch, std::size_t first,
              int n, PairBlock& b, Eigen::Vector3d* shear, Eigen::Vector3d* rolling) {
  pack<kRolling>(p, batch, first, n, b, shear, rolling);
  // Separate loops for the contact's geometry, the law's trial forces and their Coulomb cap: each a
  // shorter chain of square roots and divisions, so that the core overlaps more pairs' chains (one
  // loop over all of it is bound by their latency).
  contactGeometry(batch, first, n, b);
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    // (The trial spring and force go to the spring's and the force's rows: inputs are taken by value.)
    hertzMindlinTrial(law, b.r_eff[c], b.m_eff[c], b.overlap[c], b.nx[c], b.ny[c], b.nz[c], b.dvx[c],
                      b.dvy[c], b.dvz[c], b.sx[c], b.sy[c], b.sz[c], dt, b.sx[c], b.sy[c], b.sz[c], b.fx[c],
                      b.fy[c], b.fz[c], b.s_t[c], b.f_n[c]);
  }
  coulombCap(law, n, b);
  contactTorques<kRolling>(law, dt, n, b);
  // The springs back to their entries.
  const int* entries = batch.entry.data() + first;
  unpackSprings(entries, n, b.sx, b.sy, b.sz, shear);
  if (kRolling == kSpring) unpackSprings(entries, n, b.qx, b.qy, b.qz, rolling);
}

#ifdef FEDEM_GATHER_AVX2
// For each mask of four lanes: the 32-bit lane permutation that moves the chosen 64-bit lanes to the
// front, in order (for _mm256_permutevar8x32_epi32), and the byte shuffle that does the same to four
// 32-bit lanes (for _mm_shuffle_epi8). AVX2 has no compress instruction.
struct CompressTables {
  alignas(32) int wide[16][8];
  alignas(16) std::uint8_t narrow[16][16];
};
constexpr CompressTables makeCompressTables() {
  CompressTables t{};
  for (int m = 0; m < 16; ++m) {
    int n = 0;
    for (int l = 0; l < 4; ++l)
      if (m >> l & 1) {
        t.wide[m][2 * n] = 2 * l;
        t.wide[m][2 * n + 1] = 2 * l + 1;
        for (int b = 0; b < 4; ++b) t.narrow[m][4 * n + b] = std::uint8_t(4 * l + b);
        ++n;
      }
    for (; n < 4; ++n) {  // (the lanes past the chosen ones: anything; stored, then overwritten)
      t.wide[m][2 * n] = t.wide[m][2 * n + 1] = 0;
      for (int b = 0; b < 4; ++b) t.narrow[m][4 * n + b] = 0x80;
    }
  }
  return t;
}
constexpr CompressTables kCompress = makeCompressTables();
#endif

// Where a gather stands: the next entry, the next slot of the batch and of the opened entries.
struct GatherCursor {
  int k;
  std::size_t c, n_opened;
};

// The batch's rows and the particles' positions and radii, as the gather loops read and write them.
struct GatherRows {
  const double* __restrict x;
  const double* __restrict rad;
  int* __restrict bi;
  int* __restrict bj;
  int* __restrict bk;
  double* __restrict bdx;
  double* __restrict bdy;
  double* __restrict bdz;
};

#ifdef FEDEM_GATHER_AVX512
// GCC 12 takes the gather intrinsics' unused pass-through operand for an uninitialised read: silenced
// for this function only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// The entries up to k1, eight at a time while eight remain.
__attribute__((always_inline)) inline void gatherVectors(const int* owners, const int* neighbours, int k1,
                                                         const GatherRows& r, int* opened, std::uint8_t* live,
                                                         GatherCursor& g) {
  const double* __restrict x = r.x;
  const double* __restrict rad = r.rad;
  int* __restrict bi = r.bi;
  int* __restrict bj = r.bj;
  int* __restrict bk = r.bk;
  double* __restrict bdx = r.bdx, * __restrict bdy = r.bdy, * __restrict bdz = r.bdz;
  int k = g.k;
  std::size_t c = g.c, n_opened = g.n_opened;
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
    unsigned was = 0;  // the eight entries' flags before; their new ones are written as they are read
    for (int l = 0; l < 8; ++l) {
      was |= unsigned(live[k + l] != 0) << l;
      live[k + l] = std::uint8_t((unsigned(touch) >> l) & 1u);
    }
    const __mmask8 gone = __mmask8(~unsigned(touch) & was);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(opened + n_opened), _mm256_maskz_compress_epi32(gone, k8));
    c += std::size_t(__builtin_popcount(unsigned(touch)));
    n_opened += std::size_t(__builtin_popcount(unsigned(gone)));
  }
  g = GatherCursor{k, c, n_opened};
}
#pragma GCC diagnostic pop
#elif defined(FEDEM_GATHER_AVX2)
// The entries up to k1, four at a time while four remain.
__attribute__((always_inline)) inline void gatherVectors(const int* owners, const int* neighbours, int k1,
                                                         const GatherRows& r, int* opened, std::uint8_t* live,
                                                         GatherCursor& g) {
  const double* __restrict x = r.x;
  const double* __restrict rad = r.rad;
  int* __restrict bi = r.bi;
  int* __restrict bj = r.bj;
  int* __restrict bk = r.bk;
  double* __restrict bdx = r.bdx, * __restrict bdy = r.bdy, * __restrict bdz = r.bdz;
  int k = g.k;
  std::size_t c = g.c, n_opened = g.n_opened;
  // Four entries at a time: the positions loaded and transposed (fewer micro-ops than AVX2's gather
  // instructions, which AVX2 cores run slowly), the pairs tested, and the touching ones compressed to the
  // front of a register (a table's permutation), stored whole.
  const __m128i lane = _mm_setr_epi32(0, 1, 2, 3);
  for (; k + 4 <= k1; k += 4) {
    const __m128i i4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(owners + k));
    const __m128i j4 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(neighbours + k));
    const int* oi = owners + k;
    const int* nj = neighbours + k;
    // Four spheres' positions into x, y and z rows: (x, y) pairs by 128-bit loads, transposed.
    const auto rows = [&](const int* idx, __m256d& rx, __m256d& ry, __m256d& rz) {
      const double* a = x + 3 * idx[0];
      const double* b = x + 3 * idx[1];
      const double* e = x + 3 * idx[2];
      const double* d = x + 3 * idx[3];
      const __m256d lo = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(a)), _mm_loadu_pd(e), 1);
      const __m256d hi = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(b)), _mm_loadu_pd(d), 1);
      rx = _mm256_unpacklo_pd(lo, hi);
      ry = _mm256_unpackhi_pd(lo, hi);
      rz = _mm256_setr_pd(a[2], b[2], e[2], d[2]);
    };
    __m256d xi, yi, zi, xj, yj, zj;
    rows(oi, xi, yi, zi);
    rows(nj, xj, yj, zj);
    const __m256d dx = _mm256_sub_pd(xj, xi), dy = _mm256_sub_pd(yj, yi), dz = _mm256_sub_pd(zj, zi);
    const __m256d reach = _mm256_add_pd(_mm256_setr_pd(rad[oi[0]], rad[oi[1]], rad[oi[2]], rad[oi[3]]),
                                        _mm256_setr_pd(rad[nj[0]], rad[nj[1]], rad[nj[2]], rad[nj[3]]));
    // dx dx + dy dy + dz dz as GCC contracts it (see the AVX-512 path).
    const __m256d d2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)));
    const unsigned touch =
        unsigned(_mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_LT_OQ)));
    const __m256i wide = _mm256_load_si256(reinterpret_cast<const __m256i*>(kCompress.wide[touch]));
    const __m128i narrow = _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.narrow[touch]));
    const __m128i k4 = _mm_add_epi32(_mm_set1_epi32(k), lane);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(bi + c), _mm_shuffle_epi8(i4, narrow));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(bj + c), _mm_shuffle_epi8(j4, narrow));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(bk + c), _mm_shuffle_epi8(k4, narrow));
    const auto squeeze = [&](__m256d v) {
      return _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(v), wide));
    };
    _mm256_storeu_pd(bdx + c, squeeze(dx));
    _mm256_storeu_pd(bdy + c, squeeze(dy));
    _mm256_storeu_pd(bdz + c, squeeze(dz));
    // The four entries' flags (bytes, 0 or 1) before, as a mask; their new ones, written whole.
    std::uint32_t flags;
    std::memcpy(&flags, live + k, 4);
    const unsigned was = (flags & 1u) | (flags >> 7 & 2u) | (flags >> 14 & 4u) | (flags >> 21 & 8u);
    flags = (touch & 1u) | (touch & 2u) << 7 | (touch & 4u) << 14 | (touch & 8u) << 21;
    std::memcpy(live + k, &flags, 4);
    const unsigned gone = ~touch & was & 15u;
    _mm_storeu_si128(
        reinterpret_cast<__m128i*>(opened + n_opened),
        _mm_shuffle_epi8(k4, _mm_load_si128(reinterpret_cast<const __m128i*>(kCompress.narrow[gone]))));
    c += std::size_t(__builtin_popcount(touch));
    n_opened += std::size_t(__builtin_popcount(gone));
  }
  g = GatherCursor{k, c, n_opened};
}
#endif

// The entries up to k1, one at a time (all of them in the scalar build, and where held spheres'
// flags must be read).
__attribute__((always_inline)) inline void gatherOneByOne(const int* owners, const int* neighbours, int k1,
                                                          const std::uint8_t* active, const GatherRows& r,
                                                          int* opened, std::uint8_t* live, GatherCursor& g) {
  const double* __restrict x = r.x;
  const double* __restrict rad = r.rad;
  int* __restrict bi = r.bi;
  int* __restrict bj = r.bj;
  int* __restrict bk = r.bk;
  double* __restrict bdx = r.bdx, * __restrict bdy = r.bdy, * __restrict bdz = r.bdz;
  int k = g.k;
  std::size_t c = g.c, n_opened = g.n_opened;
  // One entry at a time: every pair is written to the next slot, and the slot advances only for a
  // pair that touches; the pairs that have stopped touching are noted the same way. The held flags are read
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
    const int was = live[k] != 0;
    live[k] = std::uint8_t(touch);
    opened[n_opened] = k;
    n_opened += std::size_t((1 - touch) & was);
  }
  g = GatherCursor{k, c, n_opened};
}

}  // namespace

std::size_t gatherTouchingPairs(const int* owners, const int* neighbours, int k0, int k1, const Particles& p,
                                const std::uint8_t* active, PairBatch& b, int* opened, std::uint8_t* live) {
  const GatherRows rows{p.position.data()->data(),
                        p.radius.data(),
                        b.i.data(),
                        b.j.data(),
                        b.entry.data(),
                        b.dx.data(),
                        b.dy.data(),
                        b.dz.data()};
  GatherCursor g{k0, b.size, 0};
#if defined(FEDEM_GATHER_AVX512) || defined(FEDEM_GATHER_AVX2)
  if (!active) gatherVectors(owners, neighbours, k1, rows, opened, live, g);
#endif
  gatherOneByOne(owners, neighbours, k1, active, rows, opened, live, g);
  b.size = g.c;
  return g.n_opened;
}

void liveFlagsFromSprings(const std::vector<Eigen::Vector3d>& shear,
                          const std::vector<Eigen::Vector3d>* rolling, std::vector<std::uint8_t>& live) {
  live.resize(shear.size());
  const bool with_rolling = rolling && rolling->size() == shear.size();
  for (std::size_t k = 0; k < shear.size(); ++k)
    live[k] = std::uint8_t(shear[k] != Eigen::Vector3d::Zero() ||
                           (with_rolling && (*rolling)[k] != Eigen::Vector3d::Zero()));
}

void forgetSprings(const int* entries, std::size_t count, Eigen::Vector3d* springs) {
  double* __restrict s = springs->data();
  for (std::size_t q = 0; q < count; ++q) {
    double* e = s + 3 * std::size_t(entries[q]);
    // (Not zero: NaN included, as Eigen's != has it.)
    if ((e[0] != 0.0) | (e[1] != 0.0) | (e[2] != 0.0)) e[0] = e[1] = e[2] = 0.0;
  }
}

void PairBatch::reserve(std::size_t n) {
  if (i.size() >= n) return;
  for (auto* a : {&i, &j, &entry}) a->resize(n);
  for (auto* a : {&dx, &dy, &dz}) a->resize(n);
}

std::size_t evaluatePairBlock(const ContactLaw& law, const Particles& p, double dt_s, const PairBatch& batch,
                              std::size_t first, std::size_t count, PairBlock& block, Eigen::Vector3d* shear,
                              Eigen::Vector3d* rolling) {
  const int n = int(std::min(count, std::size_t(PairBlock::kCapacity)));
  if (law.rollingSpring())
    evaluate<kSpring>(law, p, dt_s, batch, first, n, block, shear, rolling);
  else if (law.rolling_friction > 0.0)
    evaluate<kConstantTorque>(law, p, dt_s, batch, first, n, block, shear, rolling);
  else
    evaluate<kNoRolling>(law, p, dt_s, batch, first, n, block, shear, rolling);
  return std::size_t(n);
}

}  // namespace core
}  // namespace fedem_terramechanics
