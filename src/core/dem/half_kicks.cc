#include "fedem_terramechanics/core/dem/half_kicks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define FEDEM_KICKS_AVX2 1
#endif

namespace fedem_terramechanics {
namespace core {
namespace {

// The arrays of a range's spheres, through local pointers (through the vectors, each store, which
// may alias anything, made the compiler reload every array's address).
struct Arrays {
  explicit Arrays(Particles& p)
      : x(p.position.data()),
        v(p.velocity.data()),
        w(p.angular_velocity.data()),
        f(p.force.data()),
        t(p.torque.data()),
        mass(p.mass.data()),
        inertia(p.inertia.data()),
        radius(p.radius.data()) {}
  Eigen::Vector3d* x;
  Eigen::Vector3d* v;
  Eigen::Vector3d* w;
  Eigen::Vector3d* f;
  Eigen::Vector3d* t;
  const double* mass;
  const double* inertia;
  const double* radius;
};

// u + c f, fused where the CPU has FMA as the AVX2 path fuses it (GCC contracts the plain form so,
// clang does not across Eigen's expressions), so that a sphere gets the same bits in either path.
inline Eigen::Vector3d kicked(const Eigen::Vector3d& u, double c, const Eigen::Vector3d& f) {
#ifdef __FMA__
  return {std::fma(c, f.x(), u.x()), std::fma(c, f.y(), u.y()), std::fma(c, f.z(), u.z())};
#else
  return u + c * f;
#endif
}

// One sphere of the first kick (the scalar path, and the reference of the AVX2 one).
inline void firstKickOne(const Arrays& a, std::size_t i, bool active, double dt, const Eigen::Vector3d& g,
                         const Eigen::Vector3d* built_at, double& work, double& disp2) {
  const double m = a.mass[i];
  if (!active) {  // held still
    a.v[i].setZero();
    a.w[i].setZero();
    a.f[i] = m * g;
    a.t[i].setZero();
    return;
  }
  const Eigen::Vector3d vi = kicked(a.v[i], 0.5 * dt / m, a.f[i]);
  const Eigen::Vector3d wi = kicked(a.w[i], 0.5 * dt / a.inertia[i], a.t[i]);
  const Eigen::Vector3d dx = dt * vi;
  const Eigen::Vector3d xi = a.x[i] + dx;
  a.v[i] = vi;
  a.w[i] = wi;
  a.x[i] = xi;
  work += m * g.dot(dx);
  if (built_at) {
    const double d2 = (xi - built_at[i]).squaredNorm();
    disp2 = std::max(disp2, std::isfinite(d2) ? d2 : INFINITY);
  }
  a.f[i] = m * g;
  a.t[i].setZero();
}

// The guards' scan of one kicked sphere: whether it is finite, and inside the domain.
inline void scanOne(const Arrays& a, std::size_t i, double v2, double w2, const SecondKickContext& c,
                    int& bad, int& escaped) {
  const Eigen::Array3d xi = a.x[i].array();
  const bool outside = !(xi >= c.lo).all() || !(xi <= c.hi).all();
  if (!std::isfinite(v2 + w2) || (outside && !c.remove_escaped)) ++bad;
  escaped += outside && c.remove_escaped && std::isfinite(v2 + w2);
}

// One sphere of the second kick.
inline void secondKickOne(const Arrays& a, std::size_t i, bool active, const SecondKickContext& c, double& ke,
                          double& v2max, int& bad, int& escaped) {
  if (!active) {
    a.v[i].setZero();
    a.w[i].setZero();
    return;
  }
  const Eigen::Vector3d vi = kicked(a.v[i], c.half_dt / a.mass[i], a.f[i]);
  const Eigen::Vector3d wi = kicked(a.w[i], c.half_dt / a.inertia[i], a.t[i]);
  a.v[i] = vi;
  a.w[i] = wi;
  const double v2 = vi.squaredNorm(), w2 = wi.squaredNorm();
  if (c.rest) {
    const double r2 = a.radius[i] * a.radius[i];
    const bool still = v2 < c.rest_speed2 && w2 * r2 < c.rest_speed2;
    c.rest[i] = still ? std::min(c.rest[i] + 1, c.rest_cap) : 0;
  }
  ke += 0.5 * a.mass[i] * v2 + 0.5 * a.inertia[i] * w2;
  v2max = std::max(v2max, std::isfinite(v2) ? v2 : INFINITY);
  scanOne(a, i, v2, w2, c, bad, escaped);
}

#ifdef FEDEM_KICKS_AVX2
// The sleep counters of four kicked spheres, as secondKickOne keeps them (v2 and w2 r2 against the rest
// speed squared, each product rounded as there).
inline void restCountsOfFour(const SecondKickContext& c, const double* radius, __m256d vv, __m256d ww,
                             std::uint32_t* rest) {
  const __m256d r = _mm256_loadu_pd(radius), limit = _mm256_set1_pd(c.rest_speed2);
  const __m256d still =
      _mm256_and_pd(_mm256_cmp_pd(vv, limit, _CMP_LT_OQ),
                    _mm256_cmp_pd(_mm256_mul_pd(ww, _mm256_mul_pd(r, r)), limit, _CMP_LT_OQ));
  const int mask = _mm256_movemask_pd(still);
  for (int k = 0; k < 4; ++k) rest[k] = (mask >> k) & 1 ? std::min(rest[k] + 1, c.rest_cap) : 0;
}
#endif

// Whether the four spheres from i are all active (their flags, bytes 0 or 1, read as one word).
inline bool fourActive(const std::uint8_t* active, std::size_t i) {
  std::uint32_t flags;
  std::memcpy(&flags, active + i, 4);
  return flags == 0x01010101u;
}

// The first sphere from i on that no resting run holds (i itself when none does), the runs wholly
// before i dropped. With i rising from call to call, a pass over a range walks the runs once.
inline std::size_t pastResting(RestingRuns& r, std::size_t i) {
  while (r.first != r.last && r.first->end <= i) ++r.first;
  return r.first != r.last && r.first->begin <= i ? r.first->end : i;
}
// The first sphere of the next resting run (none: past every index).
inline std::size_t nextResting(const RestingRuns& r) { return r.first != r.last ? r.first->begin : SIZE_MAX; }

#ifdef FEDEM_KICKS_AVX2
// Four spheres' Vector3d values lie in three registers: (x0 y0 z0 x1) (y1 z1 x2 y2) (z2 x3 y3 z3). A
// value per sphere, (c0 c1 c2 c3), spread to match them:
inline __m256d spread0(__m256d c) { return _mm256_permute4x64_pd(c, 0x40); }  // c0 c0 c0 c1
inline __m256d spread1(__m256d c) { return _mm256_permute4x64_pd(c, 0xA5); }  // c1 c1 c2 c2
inline __m256d spread2(__m256d c) { return _mm256_permute4x64_pd(c, 0xFE); }  // c2 c3 c3 c3
// The three registers as rows of x, y and z.
inline void toRows(__m256d a, __m256d b, __m256d c, __m256d& x, __m256d& y, __m256d& z) {
  const __m256d ab = _mm256_blend_pd(a, b, 0xA);  // a0 b1 a2 b3
  const __m256d bc = _mm256_blend_pd(b, c, 0xA);  // b0 c1 b2 c3
  const __m256d ca = _mm256_blend_pd(c, a, 0xA);  // c0 a1 c2 a3
  // x = a0 a3 b2 c1, y = a1 b0 b3 c2, z = a2 b1 c0 c3
  x = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(ab, bc, 0x6), ca, 0x8), 0x6C);
  y = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(bc, ca, 0x6), ab, 0x8), 0xB1);
  z = _mm256_permute4x64_pd(_mm256_blend_pd(_mm256_blend_pd(ca, ab, 0x6), bc, 0x8), 0xC6);
}
// |r|^2 per sphere as Eigen's squaredNorm has it (x x + y y, then z z added by a fused multiply-add).
inline __m256d squaredNorms(__m256d a, __m256d b, __m256d c) {
  __m256d x, y, z;
  toRows(a, b, c, x, y, z);
  return _mm256_fmadd_pd(z, z, _mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(y, y)));
}
// Four spheres' three registers of a Vector3d array.
struct Three {
  __m256d r0, r1, r2;
};
// u += c f for the four spheres whose values start at u and f (c: their factors), stored; the new u.
inline Three kickFour(__m256d c, const double* f, double* u) {
  const Three n{_mm256_fmadd_pd(spread0(c), _mm256_loadu_pd(f), _mm256_loadu_pd(u)),
                _mm256_fmadd_pd(spread1(c), _mm256_loadu_pd(f + 4), _mm256_loadu_pd(u + 4)),
                _mm256_fmadd_pd(spread2(c), _mm256_loadu_pd(f + 8), _mm256_loadu_pd(u + 8))};
  _mm256_storeu_pd(u, n.r0);
  _mm256_storeu_pd(u + 4, n.r1);
  _mm256_storeu_pd(u + 8, n.r2);
  return n;
}
// A vector's components spread as the three registers lay them out.
struct Spread {
  explicit Spread(const Eigen::Vector3d& u)
      : r0(_mm256_setr_pd(u.x(), u.y(), u.z(), u.x())),
        r1(_mm256_setr_pd(u.y(), u.z(), u.x(), u.y())),
        r2(_mm256_setr_pd(u.z(), u.x(), u.y(), u.z())) {}
  __m256d r0, r1, r2;
};
// All ones in the lanes that are finite (|q| < inf: not NaN, not infinite), as std::isfinite.
inline __m256d finiteMask(__m256d q) {
  return _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), q), _mm256_set1_pd(INFINITY), _CMP_LT_OQ);
}
// All ones in the lanes where lo <= x <= hi (not for NaN).
inline __m256d within(__m256d x, __m256d lo, __m256d hi) {
  return _mm256_and_pd(_mm256_cmp_pd(x, lo, _CMP_GE_OQ), _mm256_cmp_pd(x, hi, _CMP_LE_OQ));
}
// q where it is finite, infinity where it is not (as the scalar paths' maxima take it).
inline __m256d finiteOrInfinite(__m256d q) {
  return _mm256_blendv_pd(_mm256_set1_pd(INFINITY), q, finiteMask(q));
}
inline double laneSum(__m256d q) {
  alignas(32) double l[4];
  _mm256_store_pd(l, q);
  return (l[0] + l[1]) + (l[2] + l[3]);
}
inline double laneMax(__m256d q) {
  alignas(32) double l[4];
  _mm256_store_pd(l, q);
  return std::max(std::max(l[0], l[1]), std::max(l[2], l[3]));
}
#endif

}  // namespace

void firstHalfKickAndDrift(Particles& p, std::size_t begin, std::size_t end, const std::uint8_t* active,
                           double dt, const Eigen::Vector3d& gravity, const Eigen::Vector3d* built_at,
                           FirstKickSums& sums, RestingRuns resting) {
  const Arrays a(p);
  const Eigen::Vector3d g = gravity;
  double work = 0.0, disp2 = sums.max_disp2;
  std::size_t i = begin, next_rest = nextResting(resting);
#ifdef FEDEM_KICKS_AVX2
  double* const x = a.x->data();
  double* const v = a.v->data();
  double* const w = a.w->data();
  double* const f = a.f->data();
  double* const t = a.t->data();
  const double* const x0 = built_at ? built_at->data() : nullptr;
  const __m256d h = _mm256_set1_pd(0.5 * dt), step = _mm256_set1_pd(dt), zero = _mm256_setzero_pd();
  const Spread gs(g);
  __m256d work4 = zero, disp4 = _mm256_set1_pd(disp2);
  for (; i + 4 <= end; i += 4) {
    // (Passing over whole groups of four at rest keeps the others' lanes, and so the sums' rounding.)
    if (i + 4 > next_rest) {
      const std::size_t awake = pastResting(resting, i);
      next_rest = nextResting(resting);
      if (awake >= i + 4) {
        i += 4 * ((awake - i) / 4) - 4;
        continue;
      }
    }
    if (!fourActive(active, i)) {
      for (std::size_t k = i; k < i + 4; ++k)
        firstKickOne(a, k, active[k] != 0, dt, g, built_at, work, disp2);
      continue;
    }
    const std::size_t o = 3 * i;
    const __m256d m = _mm256_loadu_pd(a.mass + i);
    const __m256d cv = _mm256_div_pd(h, m), cw = _mm256_div_pd(h, _mm256_loadu_pd(a.inertia + i));
    const Three vn = kickFour(cv, f + o, v + o);
    kickFour(cw, t + o, w + o);
    const __m256d v0 = vn.r0, v1 = vn.r1, v2 = vn.r2;
    const __m256d d0 = _mm256_mul_pd(step, v0), d1 = _mm256_mul_pd(step, v1), d2 = _mm256_mul_pd(step, v2);
    const __m256d x0n = _mm256_add_pd(_mm256_loadu_pd(x + o), d0);
    const __m256d x1n = _mm256_add_pd(_mm256_loadu_pd(x + o + 4), d1);
    const __m256d x2n = _mm256_add_pd(_mm256_loadu_pd(x + o + 8), d2);
    _mm256_storeu_pd(x + o, x0n);
    _mm256_storeu_pd(x + o + 4, x1n);
    _mm256_storeu_pd(x + o + 8, x2n);
    const __m256d mg0 = _mm256_mul_pd(spread0(m), gs.r0), mg1 = _mm256_mul_pd(spread1(m), gs.r1),
                  mg2 = _mm256_mul_pd(spread2(m), gs.r2);
    work4 = _mm256_fmadd_pd(mg0, d0, work4);
    work4 = _mm256_fmadd_pd(mg1, d1, work4);
    work4 = _mm256_fmadd_pd(mg2, d2, work4);
    _mm256_storeu_pd(f + o, mg0);
    _mm256_storeu_pd(f + o + 4, mg1);
    _mm256_storeu_pd(f + o + 8, mg2);
    _mm256_storeu_pd(t + o, zero);
    _mm256_storeu_pd(t + o + 4, zero);
    _mm256_storeu_pd(t + o + 8, zero);
    if (x0) {
      const __m256d q = squaredNorms(_mm256_sub_pd(x0n, _mm256_loadu_pd(x0 + o)),
                                     _mm256_sub_pd(x1n, _mm256_loadu_pd(x0 + o + 4)),
                                     _mm256_sub_pd(x2n, _mm256_loadu_pd(x0 + o + 8)));
      disp4 = _mm256_max_pd(disp4, finiteOrInfinite(q));
    }
  }
  work += laneSum(work4);
  disp2 = std::max(disp2, laneMax(disp4));
#endif
  for (; i < end; ++i) {
    if (i >= next_rest) {
      const std::size_t awake = pastResting(resting, i);
      next_rest = nextResting(resting);
      if (awake > i) {
        i = awake - 1;
        continue;
      }
    }
    firstKickOne(a, i, active[i] != 0, dt, g, built_at, work, disp2);
  }
  sums.gravity_work += work;
  sums.max_disp2 = disp2;
}

void secondHalfKick(Particles& p, std::size_t begin, std::size_t end, const std::uint8_t* active,
                    const SecondKickContext& c, SecondKickSums& sums) {
  const Arrays a(p);
  double ke = sums.ke, v2max = sums.v2max;
  int bad = sums.bad, escaped = sums.escaped;
  std::size_t i = begin;
#ifdef FEDEM_KICKS_AVX2
  double* const v = a.v->data();
  double* const w = a.w->data();
  const double* const x = a.x->data();
  const double* const f = a.f->data();
  const double* const t = a.t->data();
  const __m256d h = _mm256_set1_pd(c.half_dt), half = _mm256_set1_pd(0.5);
  const Spread lo(c.lo.matrix()), hi(c.hi.matrix());
  __m256d ke4 = _mm256_setzero_pd(), v2max4 = _mm256_set1_pd(v2max);
  for (; i + 4 <= end; i += 4) {
    if (!fourActive(active, i)) {
      for (std::size_t k = i; k < i + 4; ++k) secondKickOne(a, k, active[k] != 0, c, ke, v2max, bad, escaped);
      continue;
    }
    const std::size_t o = 3 * i;
    const __m256d m = _mm256_loadu_pd(a.mass + i), inertia = _mm256_loadu_pd(a.inertia + i);
    const __m256d cv = _mm256_div_pd(h, m), cw = _mm256_div_pd(h, inertia);
    const Three vn = kickFour(cv, f + o, v + o), wn = kickFour(cw, t + o, w + o);
    const __m256d vv = squaredNorms(vn.r0, vn.r1, vn.r2), ww = squaredNorms(wn.r0, wn.r1, wn.r2);
    ke4 = _mm256_add_pd(
        ke4, _mm256_fmadd_pd(_mm256_mul_pd(half, m), vv, _mm256_mul_pd(_mm256_mul_pd(half, inertia), ww)));
    v2max4 = _mm256_max_pd(v2max4, finiteOrInfinite(vv));
    if (c.rest) restCountsOfFour(c, a.radius + i, vv, ww, c.rest + i);
    // The scan: all finite and inside the domain (the usual case), or each sphere looked at.
    const __m256d finite = finiteMask(_mm256_add_pd(vv, ww));
    const __m256d x0 = _mm256_loadu_pd(x + o), x1 = _mm256_loadu_pd(x + o + 4),
                  x2 = _mm256_loadu_pd(x + o + 8);
    const __m256d in0 = within(x0, lo.r0, hi.r0), in1 = within(x1, lo.r1, hi.r1),
                  in2 = within(x2, lo.r2, hi.r2);
    if (_mm256_movemask_pd(_mm256_and_pd(_mm256_and_pd(in0, in1), _mm256_and_pd(in2, finite))) != 15) {
      alignas(32) double v2s[4], w2s[4];
      _mm256_store_pd(v2s, vv);
      _mm256_store_pd(w2s, ww);
      for (std::size_t k = 0; k < 4; ++k) scanOne(a, i + k, v2s[k], w2s[k], c, bad, escaped);
    }
  }
  ke += laneSum(ke4);
  v2max = std::max(v2max, laneMax(v2max4));
#endif
  for (; i < end; ++i) secondKickOne(a, i, active[i] != 0, c, ke, v2max, bad, escaped);
  sums.ke = ke;
  sums.v2max = v2max;
  sums.bad = bad;
  sums.escaped = escaped;
}

}  // namespace core
}  // namespace fedem_terramechanics
