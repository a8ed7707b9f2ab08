// The batched pair loop against the contact law evaluated one contact at a time (evaluateHertzMindlin
// and rollingResistanceTorque, the functions test_hertz_mindlin checks against theory).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fedem_terramechanics/core/dem/neighbor_list.h"
#include "fedem_terramechanics/core/dem/pair_batch.h"

using namespace fedem_terramechanics::core;

namespace {

struct Expected {
  Eigen::Vector3d force_on_j, torque_i, torque_j, shear, rolling;
  bool sliding;
};

// Whether spheres i and j touch, by the plain expression (for clouds with no pair within rounding of
// touching: this test is built for the baseline instruction set, the engine perhaps with FMA).
bool touchesAsPlainExpression(const Particles& p, int i, int j) {
  const double dx = p.position[j].x() - p.position[i].x(), dy = p.position[j].y() - p.position[i].y(),
               dz = p.position[j].z() - p.position[i].z(), reach = p.radius[i] + p.radius[j];
  return dx * dx + dy * dy + dz * dz < reach * reach;
}

// The pair contact one pair at a time, on Eigen vectors: what the batch must give.
Expected reference(const ContactLaw& law, const Particles& p, int i, int j, Eigen::Vector3d shear,
                   Eigen::Vector3d rolling, double dt) {
  const Eigen::Vector3d d = p.position[j] - p.position[i];
  const double dist = d.norm(), reach = p.radius[i] + p.radius[j];
  const Eigen::Vector3d n = d / dist;
  const double overlap = reach - dist;
  const Eigen::Vector3d ri = (p.radius[i] - 0.5 * overlap) * n, rj = -(p.radius[j] - 0.5 * overlap) * n;
  const Eigen::Vector3d v_rel =
      (p.velocity[j] + p.angular_velocity[j].cross(rj)) - (p.velocity[i] + p.angular_velocity[i].cross(ri));
  const double r_eff = p.radius[i] * p.radius[j] / reach;
  const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
  const ContactForce f = evaluateHertzMindlin(law, r_eff, m_eff, overlap, n, v_rel, shear, dt);
  Expected e{f.force_on_j, -ri.cross(f.force_on_j), rj.cross(f.force_on_j), shear, rolling, f.sliding};
  if (law.rollingSpring()) {
    const Eigen::Vector3d w_rel = p.angular_velocity[i] - p.angular_velocity[j];
    const double k_n = hertzNormalStiffness(law.e_star_pa, std::sqrt(r_eff * overlap));
    const double i_r = 1.0 / (1.0 / (p.inertia[i] + p.mass[i] * p.radius[i] * p.radius[i]) +
                              1.0 / (p.inertia[j] + p.mass[j] * p.radius[j] * p.radius[j]));
    const Eigen::Vector3d m = elasticPlasticRollingTorque(
        law.rolling_friction, law.rolling_damping_ratio, r_eff, k_n, f.normal_force_n, i_r,
        kRollingStopShare / (dt * (1.0 / p.inertia[i] + 1.0 / p.inertia[j])), n, w_rel, e.rolling, dt);
    e.torque_i += m;
    e.torque_j -= m;
  } else if (law.rolling_friction > 0.0) {
    const Eigen::Vector3d w_rel = p.angular_velocity[i] - p.angular_velocity[j];
    const SpinStop stop{kRollingStopShare, dt * (1.0 / p.inertia[i] + 1.0 / p.inertia[j])};
    const Eigen::Vector3d m =
        rollingResistanceTorque(law.rolling_friction, r_eff, f.normal_force_n, w_rel, stop);
    e.torque_i += m;
    e.torque_j -= m;
  }
  return e;
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double scale, const char* what, int c) {
  EXPECT_LE((a - b).norm(), 1e-9 * scale + 1e-300)
      << what << " of pair " << c << ": " << a.transpose() << " vs " << b.transpose();
}

void checkBatch(const ContactPairParams& params, std::uint32_t seed) {
  const Material sand{1e8, 0.3, 2600.0};
  const ContactLaw law = ContactLaw::make(sand, sand, params);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.005, 0.007), gap(0.0, 0.0015);
  Particles p;
  PairBatch batch;
  const int pairs = 301;  // not a multiple of any vector width
  batch.reserve(pairs);
  std::vector<Eigen::Vector3d> shear(pairs), shear_before(pairs), rolling(pairs), rolling_before(pairs);
  int sliding = 0;
  for (int c = 0; c < pairs; ++c) {
    // Pair c: spheres 2c and 2c+1, overlapping by up to 1.5 mm in a random direction.
    const double ra = radius(rng), rb = radius(rng);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    p.add(Eigen::Vector3d(u(rng), u(rng), u(rng)), ra, 2600.0);
    p.add(p.position.back() + (ra + rb - gap(rng)) * dir, rb, 2600.0);
    for (int k : {2 * c, 2 * c + 1}) {
      p.velocity[k] = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      p.angular_velocity[k] = 40.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    }
    // Springs from none to far past the friction limit (sliding), not quite in the contact plane.
    shear[c] = (c % 3 == 0 ? 0.0 : 6e-5 * (c % 7)) * Eigen::Vector3d(u(rng), u(rng), u(rng));
    shear_before[c] = shear[c];
    // Rolling springs from none to past the limit (about mu_r R* F_n ~ 1e-3 N m here).
    rolling[c] = (c % 4 == 0 ? 0.0 : 4e-4 * (c % 5)) * Eigen::Vector3d(u(rng), u(rng), u(rng));
    rolling_before[c] = rolling[c];
    batch.i[c] = 2 * c;
    batch.j[c] = 2 * c + 1;
    batch.entry[c] = c;
    const Eigen::Vector3d d = p.position[2 * c + 1] - p.position[2 * c];
    batch.dx[c] = d.x();
    batch.dy[c] = d.y();
    batch.dz[c] = d.z();
  }
  batch.size = pairs;
  const double dt = 2e-5;
  // In blocks, as the pair loop runs it; the rows of every block against the law pair by pair.
  PairBlock block;
  int blocks = 0;
  for (std::size_t first = 0; first < batch.size; ++blocks) {
    const std::size_t m =
        evaluatePairBlock(law, p, dt, batch, first, batch.size - first, block, shear.data(), rolling.data());
    ASSERT_GT(m, 0u);
    ASSERT_LE(m, std::size_t(PairBlock::kCapacity));
    for (std::size_t r = 0; r < m; ++r) {
      const int c = int(first + r);
      const Expected e = reference(law, p, 2 * c, 2 * c + 1, shear_before[c], rolling_before[c], dt);
      sliding += e.sliding;
      const double f_scale = e.force_on_j.norm(), t_scale = f_scale * 0.007;
      const Eigen::Vector3d f(block.fx[r], block.fy[r], block.fz[r]);
      const Eigen::Vector3d nxf(block.cx[r], block.cy[r], block.cz[r]);
      Eigen::Vector3d t_i = -block.arm_i[r] * nxf, t_j = -block.arm_j[r] * nxf;
      if (law.rolling_friction > 0.0) {
        const Eigen::Vector3d m_r(block.mx[r], block.my[r], block.mz[r]);
        t_i += m_r;
        t_j -= m_r;
      }
      expectNear(f, e.force_on_j, f_scale, "force", c);
      expectNear(t_i, e.torque_i, t_scale, "torque on i", c);
      expectNear(t_j, e.torque_j, t_scale, "torque on j", c);
      expectNear(shear[c], e.shear, e.shear.norm() + 1e-12, "spring", c);
      if (law.rollingSpring())
        expectNear(rolling[c], e.rolling, e.rolling.norm() + 1e-15, "rolling spring", c);
    }
    first += m;
  }
  // (301 pairs: several blocks, the last one partial.)
  EXPECT_EQ(blocks, (pairs + PairBlock::kCapacity - 1) / PairBlock::kCapacity);
  // The set must have exercised both branches of the friction law.
  EXPECT_GT(sliding, pairs / 10);
  EXPECT_LT(sliding, pairs - pairs / 10);
}

}  // namespace

TEST(PairBatch, MatchesTheLawContactByContactRestitutionDamping) {
  ContactPairParams c;
  c.friction = 0.5;
  c.restitution = 0.4;
  checkBatch(c, 1);
}

TEST(PairBatch, MatchesTheLawContactByContactRateDampingAndRollingResistance) {
  ContactPairParams c;
  c.friction = 0.3;
  c.rolling_friction = 0.2;
  c.damping_model = DampingModel::kMassProportionalRate;
  c.normal_damping_rate_per_s = 80.0;
  c.tangential_damping_rate_per_s = 60.0;
  checkBatch(c, 2);
}

TEST(PairBatch, MatchesTheLawContactByContactWithRollingSprings) {
  ContactPairParams c;
  c.friction = 0.5;
  c.restitution = 0.3;
  c.rolling_friction = 0.3;
  c.rolling_model = RollingModel::kElasticPlastic;
  checkBatch(c, 3);
}

namespace {

// A random polydisperse cloud with its neighbour list, dense enough that about half the listed pairs
// touch, and long rows (a vector path runs whole eights of entries).
struct Cloud {
  Particles p;
  NeighborList list{0.002};
};

Cloud makeCloud(std::uint32_t seed) {
  Cloud c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 0.08), radius(0.005, 0.007);
  for (int k = 0; k < 1500; ++k) c.p.add(Eigen::Vector3d(u(rng), u(rng), u(rng)), radius(rng), 2600.0);
  c.list.build(c.p);
  return c;
}

// The pairs a gather keeps, and the entries it reports opened, over the whole list in chunks.
struct Gathered {
  std::vector<int> i, j, entry, opened;
  std::vector<double> dx, dy, dz;
};

Gathered gatherAll(const Cloud& c, const std::uint8_t* active, int chunk) {
  Gathered g;
  PairBatch batch;
  std::vector<int> opened(std::size_t(chunk + kGatherSlack));
  const int entries = int(c.list.pairCount());
  std::vector<std::uint8_t> live(std::size_t(entries), 1);  // every entry reported when it does not touch
  for (int k = 0; k < entries; k += chunk) {
    batch.clear();
    batch.reserve(std::size_t(chunk + kGatherSlack));
    const std::size_t n_opened =
        gatherTouchingPairs(c.list.owners(), c.list.neighbors(), k, std::min(k + chunk, entries), c.p, active,
                            batch, opened.data(), live.data());
    for (std::size_t q = 0; q < batch.size; ++q) {
      g.i.push_back(batch.i[q]);
      g.j.push_back(batch.j[q]);
      g.entry.push_back(batch.entry[q]);
      g.dx.push_back(batch.dx[q]);
      g.dy.push_back(batch.dy[q]);
      g.dz.push_back(batch.dz[q]);
    }
    g.opened.insert(g.opened.end(), opened.begin(), opened.begin() + std::ptrdiff_t(n_opened));
  }
  return g;
}

}  // namespace

TEST(PairBatch, GatherKeepsExactlyTheTouchingPairsInEntryOrder) {
  const Cloud c = makeCloud(7);
  const Gathered g = gatherAll(c, nullptr, 256);
  // Against the list entry by entry.
  std::vector<int> touching, open;
  for (std::size_t i = 0; i < c.p.size(); ++i)
    for (int k = c.list.begin(i); k < c.list.begin(i + 1); ++k) {
      const int j = c.list.neighbor(k);
      const Eigen::Vector3d d = c.p.position[std::size_t(j)] - c.p.position[i];
      const double reach = c.p.radius[i] + c.p.radius[std::size_t(j)];
      (d.squaredNorm() < reach * reach ? touching : open).push_back(k);
      if (d.squaredNorm() < reach * reach) {
        const std::size_t q = touching.size() - 1;
        ASSERT_LT(q, g.i.size());
        EXPECT_EQ(g.i[q], int(i));
        EXPECT_EQ(g.j[q], j);
        EXPECT_EQ(g.dx[q], d.x());
        EXPECT_EQ(g.dy[q], d.y());
        EXPECT_EQ(g.dz[q], d.z());
      }
    }
  EXPECT_EQ(g.entry, touching);
  EXPECT_EQ(g.opened, open);
  EXPECT_GT(touching.size(), c.list.pairCount() / 5);  // both kinds are well represented
  EXPECT_GT(open.size(), c.list.pairCount() / 5);
}

TEST(PairBatch, GatherIsTheSameOnTheVectorAndTheScalarPathAndForAnyChunk) {
  // All flags set sends every entry down the one-at-a-time path; none given, down the vector path
  // where the build has one (AVX-512). The pairs, their offsets and the opened entries must agree to
  // the bit, whatever the chunk (chunks not a multiple of eight leave scalar tails).
  const Cloud c = makeCloud(8);
  const std::vector<std::uint8_t> all(c.p.size(), 1);
  const Gathered vec = gatherAll(c, nullptr, 256), scalar = gatherAll(c, all.data(), 256),
                 odd = gatherAll(c, nullptr, 13), eights = gatherAll(c, nullptr, 8);
  for (const Gathered* g : {&scalar, &odd, &eights}) {
    EXPECT_EQ(g->i, vec.i);
    EXPECT_EQ(g->j, vec.j);
    EXPECT_EQ(g->entry, vec.entry);
    EXPECT_EQ(g->dx, vec.dx);
    EXPECT_EQ(g->dy, vec.dy);
    EXPECT_EQ(g->dz, vec.dz);
    EXPECT_EQ(g->opened, vec.opened);
  }
}

TEST(PairBatch, GatherLeavesOutPairsOfTwoHeldSpheres) {
  const Cloud c = makeCloud(9);
  std::vector<std::uint8_t> active(c.p.size());
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = std::uint8_t(i % 3 == 0);
  const Gathered all = gatherAll(c, nullptr, 256), some = gatherAll(c, active.data(), 256);
  std::vector<int> kept, opened;
  for (std::size_t q = 0; q < all.entry.size(); ++q)
    if (active[std::size_t(all.i[q])] || active[std::size_t(all.j[q])]) kept.push_back(all.entry[q]);
  for (int k : all.opened)
    if (active[std::size_t(c.list.owners()[k])] || active[std::size_t(c.list.neighbor(k))])
      opened.push_back(k);
  EXPECT_EQ(some.entry, kept);
  EXPECT_EQ(some.opened, opened);
  EXPECT_LT(kept.size(), all.entry.size());
}

TEST(PairBatch, GatherDecidesPairsWithinUlpsOfTouchingAsItsOneByOneLoopDoes) {
  // Pairs set at reach (1 + k eps), k = -6 ... 6, in random directions: the two orders of fused
  // multiply-adds disagree on some of them, so a vector path that rounded otherwise than the loop
  // that takes one entry at a time (the plain expression, compiled in the same build of the engine)
  // would keep other pairs and change a run.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(0.005, 0.007);
  Particles p;
  std::vector<int> owners, neighbours;
  for (int c = 0; c < 4000; ++c) {
    const double ra = radius(rng), rb = radius(rng);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double eps = std::numeric_limits<double>::epsilon() * double(c % 13 - 6);
    p.add(Eigen::Vector3d(u(rng), u(rng), u(rng)), ra, 2600.0);
    p.add(p.position.back() + (ra + rb) * (1.0 + eps) * dir, rb, 2600.0);
    owners.push_back(2 * c);
    neighbours.push_back(2 * c + 1);
  }
  const int entries = int(owners.size());
  // gather(active): the pairs kept, in entry order; with `active` given (every sphere active) each
  // entry goes through the one-by-one loop.
  const auto gather = [&](const std::uint8_t* active) {
    PairBatch batch;
    batch.reserve(std::size_t(entries + kGatherSlack));
    std::vector<int> opened(std::size_t(entries + kGatherSlack));
    std::vector<std::uint8_t> live(std::size_t(entries), 1);
    gatherTouchingPairs(owners.data(), neighbours.data(), 0, entries, p, active, batch, opened.data(),
                        live.data());
    return std::vector<int>(batch.entry.begin(), batch.entry.begin() + std::ptrdiff_t(batch.size));
  };
  const std::vector<std::uint8_t> all_active(p.size(), 1);
  const std::vector<int> expected = gather(all_active.data());
  EXPECT_EQ(gather(nullptr), expected);
  const int touching = int(expected.size());
  EXPECT_GT(touching, entries / 5);  // both sides of touching are there
  EXPECT_LT(touching, entries - entries / 5);
}

TEST(PairBatch, ForgetSpringsZeroesExactlyTheListedEntries) {
  std::vector<Eigen::Vector3d> springs = {
      {1e-5, 0.0, 0.0}, {0.0, 0.0, -2e-6}, {0.0, 0.0, 0.0}, {std::nan(""), 0.0, 0.0}, {3e-6, 1e-6, 0.0}};
  const std::vector<int> opened = {1, 2, 3};
  forgetSprings(opened.data(), opened.size(), springs.data());
  EXPECT_EQ(springs[0], Eigen::Vector3d(1e-5, 0.0, 0.0));  // not listed: kept
  EXPECT_EQ(springs[1], Eigen::Vector3d::Zero());
  EXPECT_EQ(springs[2], Eigen::Vector3d::Zero());
  EXPECT_EQ(springs[3], Eigen::Vector3d::Zero());  // a NaN spring is forgotten too
  EXPECT_EQ(springs[4], Eigen::Vector3d(3e-6, 1e-6, 0.0));
}

TEST(PairBatch, GatherReportsOnlyTheContactsThatOpenAndKeepsTheFlags) {
  // Flags set on every other entry: an entry that does not touch is reported only if its flag was set;
  // afterwards each flag says whether its pair touches; held pairs keep theirs.
  const Cloud c = makeCloud(13);
  const int entries = int(c.list.pairCount());
  std::vector<std::uint8_t> active(c.p.size());
  for (std::size_t i = 0; i < active.size(); ++i) active[i] = std::uint8_t(i % 4 != 0);
  const std::uint8_t* const held_flags[] = {nullptr, active.data()};
  for (const std::uint8_t* held : held_flags) {
    std::vector<std::uint8_t> live(static_cast<std::size_t>(entries));
    for (int k = 0; k < entries; ++k) live[std::size_t(k)] = std::uint8_t(k % 2);
    const std::vector<std::uint8_t> before = live;
    PairBatch batch;
    batch.reserve(std::size_t(entries + kGatherSlack));
    std::vector<int> opened(std::size_t(entries + kGatherSlack));
    const std::size_t n_opened = gatherTouchingPairs(c.list.owners(), c.list.neighbors(), 0, entries, c.p,
                                                     held, batch, opened.data(), live.data());
    std::vector<int> expected_opened;
    int left_out = 0;  // entries that do not touch and whose flag was not set
    for (int k = 0; k < entries; ++k) {
      const int i = c.list.owners()[k], j = c.list.neighbor(k);
      const bool skipped = held && !held[i] && !held[j];
      const bool touch = touchesAsPlainExpression(c.p, i, j);
      if (skipped) {
        EXPECT_EQ(live[std::size_t(k)], before[std::size_t(k)]) << "held pair " << k;
        continue;
      }
      EXPECT_EQ(live[std::size_t(k)], std::uint8_t(touch)) << "entry " << k;
      if (!touch && before[std::size_t(k)]) expected_opened.push_back(k);
      left_out += !touch && !before[std::size_t(k)];
    }
    EXPECT_EQ(std::vector<int>(opened.begin(), opened.begin() + std::ptrdiff_t(n_opened)), expected_opened);
    EXPECT_GT(expected_opened.size(), 10u);
    EXPECT_GT(left_out, 10);
  }
}

TEST(PairBatch, LiveFlagsAreMadeFromTheSprings) {
  const std::vector<Eigen::Vector3d> shear = {{0, 0, 0}, {1e-6, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const std::vector<Eigen::Vector3d> rolling = {{0, 0, 0}, {0, 0, 0}, {0, 2e-4, 0}, {0, 0, 0}};
  std::vector<std::uint8_t> live;
  liveFlagsFromSprings(shear, nullptr, live);
  EXPECT_EQ(live, (std::vector<std::uint8_t>{0, 1, 0, 0}));
  liveFlagsFromSprings(shear, &rolling, live);
  EXPECT_EQ(live, (std::vector<std::uint8_t>{0, 1, 1, 0}));
}
