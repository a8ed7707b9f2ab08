// The half kicks (four spheres at a time in the engine's AVX2 and AVX-512 builds) against the plain
// formulas on Eigen vectors, sphere by sphere: the velocities, spins and positions to within the
// rounding of a fused multiply-add, the sums to rounding; and the vector path against the loop
// after it, to the bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "fedem_terramechanics/core/dem/half_kicks.h"

namespace fedem_terramechanics {
namespace core {
namespace {

struct Case {
  Particles p;
  std::vector<std::uint8_t> active;
  std::vector<Eigen::Vector3d> built_at;
};

// n spheres with random state; every seventh held, and a few not finite or outside [0, 1]^3.
Case randomCase(std::size_t n, bool strays) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.1, 0.9);
  Case c;
  for (std::size_t i = 0; i < n; ++i) {
    c.p.add(Eigen::Vector3d(pos(rng), pos(rng), pos(rng)), 0.005 + 0.001 * u(rng), 2400);
    c.p.velocity[i] = Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.p.angular_velocity[i] = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.p.force[i] = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.p.torque[i] = 1e-4 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.active.push_back(i % 7 != 3);
    c.built_at.push_back(c.p.position[i] + 1e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
  }
  if (strays) {
    c.p.velocity[5].x() = NAN;
    c.p.torque[9].z() = INFINITY;
    c.p.position[13].y() = 1.5;   // outside
    c.p.position[22].x() = -0.5;  // outside
  }
  return c;
}

// a and b are the same number, or within 4 units in the last place: the library's build of the kicks
// may contract v + (h / m) f into a fused multiply-add where the test's build does not.
bool closeOrSame(double a, double b) {
  if (std::memcmp(&a, &b, 8) == 0) return true;  // (NaN equal to NaN, infinities)
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if ((ia < 0) != (ib < 0)) return a == b;  // (+0 and -0)
  return std::llabs(ia - ib) <= 4;
}

void expectSameState(const Particles& a, const Particles& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(closeOrSame(a.position[i][k], b.position[i][k])) << "position " << i;
      EXPECT_TRUE(closeOrSame(a.velocity[i][k], b.velocity[i][k])) << "velocity " << i;
      EXPECT_TRUE(closeOrSame(a.angular_velocity[i][k], b.angular_velocity[i][k])) << "spin " << i;
      EXPECT_TRUE(closeOrSame(a.force[i][k], b.force[i][k])) << "force " << i;
      EXPECT_TRUE(closeOrSame(a.torque[i][k], b.torque[i][k])) << "torque " << i;
    }
  }
}

// The spheres from `from` on, bit for bit.
void expectIdentical(const Particles& a, const Particles& b, std::size_t from) {
  for (std::size_t i = from; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(a.position[i].data(), b.position[i].data(), 24), 0) << "position " << i;
    EXPECT_EQ(std::memcmp(a.velocity[i].data(), b.velocity[i].data(), 24), 0) << "velocity " << i;
    EXPECT_EQ(std::memcmp(a.angular_velocity[i].data(), b.angular_velocity[i].data(), 24), 0) << "spin " << i;
  }
}

TEST(HalfKicks, FirstKickMatchesThePlainFormulas) {
  const double dt = 1e-5;
  const Eigen::Vector3d g(0.1, -0.2, -9.81);
  for (const std::size_t begin : {0, 1, 3}) {
    Case c = randomCase(45, false);
    Particles ref = c.p;
    double work = 0.0, disp2 = 0.0;
    for (std::size_t i = begin; i < ref.size(); ++i) {
      const double m = ref.mass[i];
      if (c.active[i]) {
        ref.velocity[i] += 0.5 * dt / m * ref.force[i];
        ref.angular_velocity[i] += 0.5 * dt / ref.inertia[i] * ref.torque[i];
        const Eigen::Vector3d dx = dt * ref.velocity[i];
        ref.position[i] += dx;
        work += m * g.dot(dx);
        disp2 = std::max(disp2, (ref.position[i] - c.built_at[i]).squaredNorm());
      } else {
        ref.velocity[i].setZero();
        ref.angular_velocity[i].setZero();
      }
      ref.force[i] = m * g;
      ref.torque[i].setZero();
    }
    FirstKickSums sums;
    firstHalfKickAndDrift(c.p, begin, c.p.size(), c.active.data(), dt, g, c.built_at.data(), sums);
    // (The spheres before `begin` are left as they were, in both.)
    expectSameState(c.p, ref);
    EXPECT_NEAR(sums.gravity_work, work, 1e-12 * std::abs(work));
    EXPECT_DOUBLE_EQ(sums.max_disp2, disp2);
    // Without the list's positions, no displacement is looked at.
    FirstKickSums none;
    firstHalfKickAndDrift(c.p, begin, c.p.size(), c.active.data(), dt, g, nullptr, none);
    EXPECT_EQ(none.max_disp2, 0.0);
  }
}

TEST(HalfKicks, FirstKickReportsANonFiniteDisplacement) {
  Case c = randomCase(16, false);
  c.p.force[6].y() = NAN;
  FirstKickSums sums;
  firstHalfKickAndDrift(c.p, 0, c.p.size(), c.active.data(), 1e-5, Eigen::Vector3d(0, 0, -9.81),
                        c.built_at.data(), sums);
  EXPECT_EQ(sums.max_disp2, INFINITY);
}

TEST(HalfKicks, SecondKickMatchesThePlainFormulasAndFindsStrays) {
  for (const bool remove : {false, true}) {
    Case c = randomCase(45, true);
    SecondKickContext k;
    k.half_dt = 5e-6;
    k.lo = Eigen::Array3d::Zero();
    k.hi = Eigen::Array3d::Ones();
    k.remove_escaped = remove;
    Particles ref = c.p;
    int bad = 0, escaped = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      if (!c.active[i]) {
        ref.velocity[i].setZero();
        ref.angular_velocity[i].setZero();
        continue;
      }
      ref.velocity[i] += k.half_dt / ref.mass[i] * ref.force[i];
      ref.angular_velocity[i] += k.half_dt / ref.inertia[i] * ref.torque[i];
      const double v2 = ref.velocity[i].squaredNorm(), w2 = ref.angular_velocity[i].squaredNorm();
      const bool outside =
          !(ref.position[i].array() >= k.lo).all() || !(ref.position[i].array() <= k.hi).all();
      bad += !std::isfinite(v2 + w2) || (outside && !remove);
      escaped += outside && remove && std::isfinite(v2 + w2);
    }
    SecondKickSums sums;
    secondHalfKick(c.p, 0, c.p.size(), c.active.data(), k, sums);
    expectSameState(c.p, ref);
    EXPECT_EQ(sums.v2max, INFINITY);  // sphere 5's
    EXPECT_EQ(sums.bad, bad);
    EXPECT_EQ(sums.bad, remove ? 2 : 4);  // spheres 5 and 9, and 13 and 22 unless removed
    EXPECT_EQ(sums.escaped, escaped);
    EXPECT_EQ(sums.escaped, remove ? 2 : 0);
    // Finite and inside: the sums.
    Case d = randomCase(45, false);
    Particles ref2 = d.p;
    SecondKickSums clean;
    secondHalfKick(d.p, 0, d.p.size(), d.active.data(), k, clean);
    double ke2 = 0.0, v2max2 = 0.0;
    for (std::size_t i = 0; i < ref2.size(); ++i) {
      if (!d.active[i]) continue;
      const Eigen::Vector3d v = ref2.velocity[i] + k.half_dt / ref2.mass[i] * ref2.force[i];
      const Eigen::Vector3d w = ref2.angular_velocity[i] + k.half_dt / ref2.inertia[i] * ref2.torque[i];
      ke2 += 0.5 * ref2.mass[i] * v.squaredNorm() + 0.5 * ref2.inertia[i] * w.squaredNorm();
      v2max2 = std::max(v2max2, v.squaredNorm());
    }
    EXPECT_NEAR(clean.ke, ke2, 1e-12 * ke2);
    EXPECT_DOUBLE_EQ(clean.v2max, v2max2);
    EXPECT_EQ(clean.bad, 0);
    EXPECT_EQ(clean.escaped, 0);
  }
}

// A sphere is kicked to the same bits whether it falls in a vector of four or in the loop after
// them: a run started three spheres later puts the last vector's spheres in that loop.
TEST(HalfKicks, KicksAreTheSameWhereverARunStarts) {
  const Eigen::Vector3d g(0.1, -0.2, -9.81);
  Case a = randomCase(45, false), b = randomCase(45, false);
  FirstKickSums sa, sb;
  firstHalfKickAndDrift(a.p, 0, a.p.size(), a.active.data(), 1e-5, g, a.built_at.data(), sa);
  firstHalfKickAndDrift(b.p, 3, b.p.size(), b.active.data(), 1e-5, g, b.built_at.data(), sb);
  expectIdentical(a.p, b.p, 3);
  SecondKickContext k;
  k.half_dt = 5e-6;
  k.lo = Eigen::Array3d::Zero();
  k.hi = Eigen::Array3d::Ones();
  SecondKickSums ka, kb;
  secondHalfKick(a.p, 0, a.p.size(), a.active.data(), k, ka);
  secondHalfKick(b.p, 3, b.p.size(), b.active.data(), k, kb);
  expectIdentical(a.p, b.p, 3);
}

// Runs of held spheres at rest are passed over with the same results to the bit, the sums included:
// runs of every length and offset against the groups of four, a group half in a run.
TEST(HalfKicks, FirstKickPassesOverRestingSpheresWithTheSameResults) {
  const Eigen::Vector3d g(0.1, -0.2, -9.81);
  Case a = randomCase(61, false);
  const std::vector<SphereRun> runs{{2, 3}, {6, 17}, {21, 29}, {40, 41}, {44, 52}, {58, 61}};
  for (const SphereRun& r : runs)
    for (std::size_t i = r.begin; i < r.end; ++i) {  // held, at rest
      a.active[i] = 0;
      a.p.velocity[i].setZero();
      a.p.angular_velocity[i].setZero();
      a.p.force[i] = a.p.mass[i] * g;
      a.p.torque[i].setZero();
    }
  Case c = a, d = a;
  FirstKickSums sa, sc;
  firstHalfKickAndDrift(a.p, 0, a.p.size(), a.active.data(), 1e-5, g, a.built_at.data(), sa);
  firstHalfKickAndDrift(c.p, 0, c.p.size(), c.active.data(), 1e-5, g, c.built_at.data(), sc,
                        RestingRuns{runs.data(), runs.data() + runs.size()});
  expectIdentical(a.p, c.p, 0);
  for (std::size_t i = 0; i < a.p.size(); ++i) {
    EXPECT_EQ(a.p.force[i], c.p.force[i]) << i;
    EXPECT_EQ(a.p.torque[i], c.p.torque[i]) << i;
  }
  EXPECT_EQ(std::memcmp(&sa.gravity_work, &sc.gravity_work, 8), 0)
      << sa.gravity_work << " " << sc.gravity_work;
  EXPECT_EQ(sa.max_disp2, sc.max_disp2);
  // A run the kick must not pass over (its spheres were moving) shows that it does pass over them.
  d.p.velocity[10] = Eigen::Vector3d(1, 0, 0);
  FirstKickSums sd;
  firstHalfKickAndDrift(d.p, 0, d.p.size(), d.active.data(), 1e-5, g, d.built_at.data(), sd,
                        RestingRuns{runs.data(), runs.data() + runs.size()});
  EXPECT_EQ(d.p.velocity[10], Eigen::Vector3d(1, 0, 0));
}

TEST(HalfKicks, SecondKickCountsRestingSpheres) {
  Case c = randomCase(12, false);
  for (std::size_t i = 0; i < 12; ++i) {
    c.active[i] = 1;
    c.p.velocity[i] = Eigen::Vector3d::Constant(i < 6 ? 1e-5 : 1.0);
    c.p.angular_velocity[i].setZero();
    c.p.force[i].setZero();
    c.p.torque[i].setZero();
  }
  std::vector<std::uint32_t> rest(12, 4);
  SecondKickContext k;
  k.half_dt = 5e-6;
  k.lo = Eigen::Array3d::Zero();
  k.hi = Eigen::Array3d::Ones();
  k.rest = rest.data();
  k.rest_speed2 = 1e-6;
  k.rest_cap = 5;
  SecondKickSums sums;
  secondHalfKick(c.p, 0, 12, c.active.data(), k, sums);
  for (std::size_t i = 0; i < 12; ++i) EXPECT_EQ(rest[i], i < 6 ? 5u : 0u) << i;
}

// The sleep counters change nothing else, and every sphere's follows the rule, in a vector of four or
// in the loop after them: still (v^2 and w^2 r^2 below the rest speed squared) counts up to the cap,
// moving resets.
TEST(HalfKicks, SleepCountersFollowTheRuleAndChangeNothingElse) {
  Case with = randomCase(45, false), without = randomCase(45, false);
  std::vector<std::uint32_t> rest(45);
  for (std::size_t i = 0; i < 45; ++i) {
    rest[i] = std::uint32_t(i % 7);
    for (Case* c : {&with, &without}) {  // a third of the spheres still, a third moving, a third spinning
      c->p.velocity[i] *= i % 3 == 0 ? 1e-4 : 1.0;
      c->p.angular_velocity[i] *= i % 3 == 2 ? 1.0 : 1e-4;
    }
  }
  SecondKickContext k;
  k.half_dt = 5e-6;
  k.lo = Eigen::Array3d::Zero();
  k.hi = Eigen::Array3d::Ones();
  SecondKickSums a, b;
  secondHalfKick(without.p, 3, 45, without.active.data(), k, a);
  const std::vector<std::uint32_t> before = rest;
  k.rest = rest.data();
  k.rest_speed2 = 1e-4;
  k.rest_cap = 5;
  secondHalfKick(with.p, 3, 45, with.active.data(), k, b);
  expectIdentical(with.p, without.p, 0);
  int still = 0;
  for (std::size_t i = 0; i < 45; ++i) {
    const double v2 = with.p.velocity[i].squaredNorm(), w2 = with.p.angular_velocity[i].squaredNorm();
    const double r2 = with.p.radius[i] * with.p.radius[i];
    const bool rests = with.active[i] && v2 < k.rest_speed2 && w2 * r2 < k.rest_speed2;
    const std::uint32_t expected = i < 3 || !with.active[i] ? before[i]
                                   : rests                  ? std::min(before[i] + 1, 5u)
                                                            : 0u;
    EXPECT_EQ(rest[i], expected) << i;
    still += i >= 3 && rests;
  }
  EXPECT_GT(still, 3);  // the case has resting spheres to count
}

}  // namespace
}  // namespace core
}  // namespace fedem_terramechanics
