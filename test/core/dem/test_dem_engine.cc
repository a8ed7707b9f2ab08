// The DEM engine as a machine: thread-count independence, particle order independence, guards,
// the time-step check and bit-exact restarts.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <string>

#include "fedem_terramechanics/core/dem/dem_state_file.h"
#include "fedem_terramechanics/core/rig/state_file.h"

using namespace fedem_terramechanics::core;

namespace {
// A loose lattice of jittered polydisperse spheres falling into an open box.
struct Bed {
  DemConfig config;
  ContactPairParams wall;
  std::vector<std::pair<Eigen::Vector3d, double>> spheres;
};

Bed makeBed(int nx, int ny, int nz, unsigned seed) {
  Bed b;
  b.config.particle_material = Material{1e7, 0.3, 2400};
  b.config.particle_contact.friction = 0.4;
  b.config.particle_contact.restitution = 0.4;
  b.config.time_step_s = 2e-5;
  b.wall.friction = 0.3;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> r(0.005, 0.007), j(-0.0005, 0.0005);
  for (int k = 0; k < nz; ++k)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        // (one draw after another: a call's arguments are evaluated in an order each compiler chooses)
        const double jy = j(rng), jx = j(rng), radius = r(rng);
        b.spheres.push_back(
            {Eigen::Vector3d(0.008 + 0.0155 * x + jx, 0.008 + 0.0155 * y + jy, 0.008 + 0.0155 * k), radius});
      }
  return b;
}

// The same bed with the elastic-plastic rolling springs (sand-sand and sand-box): more history to keep.
Bed withRollingSprings(Bed b) {
  for (ContactPairParams* c : {&b.config.particle_contact, &b.wall}) {
    c->rolling_friction = 0.3;
    c->rolling_model = RollingModel::kElasticPlastic;
  }
  return b;
}

std::unique_ptr<DemSystem> build(const Bed& b, const std::vector<int>& order = {}) {
  auto dem = std::make_unique<DemSystem>(b.config);
  double hx = 0, hy = 0;
  for (const auto& s : b.spheres) {
    hx = std::max(hx, s.first.x() + 0.008);
    hy = std::max(hy, s.first.y() + 0.008);
  }
  dem->addSurface(std::make_shared<MeshSurface>("box", makeOpenBoxMesh({0, 0, 0}, {hx, hy, 1.0}, 4), 0),
                  b.config.particle_material, b.wall);
  for (std::size_t k = 0; k < b.spheres.size(); ++k) {
    const auto& s = b.spheres[order.empty() ? k : order[k]];
    dem->particles().add(s.first, s.second, 2400);
  }
  return dem;
}

// Final positions indexed by the sphere's place in b.spheres.
std::vector<Eigen::Vector3d> positionsByInput(const DemSystem& dem, const std::vector<int>& order) {
  const Particles& p = dem.particles();
  std::vector<Eigen::Vector3d> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[order.empty() ? p.id[i] : order[p.id[i]]] = p.position[i];
  return out;
}
}  // namespace

namespace {
std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// With `region_share` < 1, only the spheres in the first region_share of the bed's length are active:
// the threads' shares of the slabs are then far from even (thread_partition.h).
void expectOneAndTwoThreadsBitIdentical(const Bed& b, double region_share = 1.0) {
  std::vector<std::vector<Eigen::Vector3d>> result;
  std::vector<std::string> files;
  double x_lo = INFINITY, x_hi = -INFINITY;
  for (const auto& s : b.spheres) {
    x_lo = std::min(x_lo, s.first.x());
    x_hi = std::max(x_hi, s.first.x());
  }
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    auto dem = build(b);
    if (region_share < 1.0)
      dem->setActiveRegion(
          Eigen::AlignedBox3d(Eigen::Vector3d(x_lo - 1.0, -1.0, -1.0),
                              Eigen::Vector3d(x_lo + region_share * (x_hi - x_lo), 1.0, 2.0)));
    for (int s = 0; s < 1000; ++s) dem->step();
    EXPECT_GT(dem->neighbors().builds(), 1);  // re-sorting happened along the way
    result.push_back(positionsByInput(*dem, {}));
    // The whole state as a file: springs, lists and the wall contacts' history too, byte for byte
    // (the file holds no uninitialised padding).
    const std::string path = ::testing::TempDir() + "threads_" + std::to_string(threads) + ".fedemstate";
    saveDemState(path, *dem, "test");
    files.push_back(fileBytes(path));
    std::remove(path.c_str());
  }
  omp_set_num_threads(2);
  ASSERT_EQ(result[0].size(), result[1].size());
  for (std::size_t i = 0; i < result[0].size(); ++i) ASSERT_EQ(result[0][i], result[1][i]) << "sphere " << i;
  ASSERT_GT(files[0].size(), 100000u);
  EXPECT_TRUE(files[0] == files[1]) << "the state files of the 1- and 2-thread runs differ";
}

void expectReorderingChangesNothing(const Bed& b) {
  std::vector<int> shuffled(b.spheres.size());
  for (std::size_t i = 0; i < shuffled.size(); ++i) shuffled[i] = int(i);
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(9));
  auto a = build(b), c = build(b, shuffled);
  for (int s = 0; s < 3000; ++s) {
    a->step();
    c->step();
  }
  const auto pa = positionsByInput(*a, {}), pc = positionsByInput(*c, shuffled);
  double worst = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pc[i]).norm());
  EXPECT_LT(worst, 1e-9);  // the same physics; only the order of summation differs
  EXPECT_GT(a->pairContacts(), 100);
}
}  // namespace

TEST(DemEngine, OneAndTwoThreadsAreBitIdentical) {
  expectOneAndTwoThreadsBitIdentical(makeBed(20, 16, 16, 1));  // 5120 spheres: the parallel loops run
}

TEST(DemEngine, OneAndTwoThreadsAreBitIdenticalWithAnActiveRegion) {
  expectOneAndTwoThreadsBitIdentical(makeBed(20, 16, 16, 1), 0.3);
}

TEST(DemEngine, OneAndTwoThreadsAreBitIdenticalWithRollingSprings) {
  expectOneAndTwoThreadsBitIdentical(withRollingSprings(makeBed(20, 16, 16, 1)));
}

TEST(DemEngine, ReorderingTheParticlesChangesNothing) { expectReorderingChangesNothing(makeBed(8, 8, 6, 2)); }

TEST(DemEngine, ReorderingTheParticlesChangesNothingWithRollingSprings) {
  expectReorderingChangesNothing(withRollingSprings(makeBed(8, 8, 6, 2)));
}

TEST(DemEngine, TimeStepAboveTheStabilityLimitIsRefusedWithBothFigures) {
  Bed b = makeBed(3, 3, 2, 3);
  b.config.particle_material.youngs_modulus_pa = 7.5e10;  // the seed's sand with the seed's step
  b.config.time_step_s = 1e-5;
  auto dem = build(b);
  const DemTimeScales t = dem->timeScales();
  double r_min = 1;
  for (double r : dem->particles().radius) r_min = std::min(r_min, r);
  EXPECT_NEAR(t.rayleigh_s, M_PI * r_min * std::sqrt(2400 / (7.5e10 / 2.6)) / (0.1631 * 0.3 + 0.8766), 1e-12);
  EXPECT_LT(t.rayleigh_s, 0.6e-5);  // 4.9e-6 s at 5 mm; the seed's 1e-5 s is twice that
  try {
    dem->step();
    FAIL() << "accepted the seed's step";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    char figures[200];
    std::snprintf(figures, sizeof figures, "Rayleigh time %g s", t.rayleigh_s);
    EXPECT_NE(m.find(figures), std::string::npos) << m;
    std::snprintf(figures, sizeof figures, "Hertz collision time %g s", t.hertz_s);
    EXPECT_NE(m.find(figures), std::string::npos) << m;
    std::snprintf(figures, sizeof figures, "largest allowed step %g s", t.max_time_step_s);
    EXPECT_NE(m.find(figures), std::string::npos) << m;
  }
  b.config.allow_unstable_time_step = true;
  EXPECT_NO_THROW(build(b)->step());
}

// The seed's own pair (75 GPa, 1e-5 s, twice the Rayleigh time) survives a gentle settling of a small
// bed; four times the seed's step does not, and a guard stops it cleanly.
TEST(DemEngine, AStepFarPastTheLimitBlowsUpAndAGuardStopsItCleanly) {
  Bed b = makeBed(6, 6, 6, 4);
  b.config.particle_material.youngs_modulus_pa = 7.5e10;
  b.config.time_step_s = 4e-5;
  b.config.allow_unstable_time_step = true;
  b.config.guards.checkpoint_interval_steps = 100;
  auto dem = build(b);
  std::string message;
  std::int64_t steps = 0;
  try {
    for (; steps < 20000; ++steps) dem->step();
  } catch (const SimulationError& e) {
    message = e.what();
  }
  ASSERT_FALSE(message.empty()) << "the unstable run never tripped a guard";
  EXPECT_NE(message.find("restored the last good state"), std::string::npos) << message;
  // The state is the last checkpoint: finite, and within the domain.
  EXPECT_EQ(dem->stepCount() % 100, 0);
  for (const auto& x : dem->particles().position) ASSERT_TRUE(x.allFinite());
}

TEST(DemEngine, SpeedDomainNaNAndEnergyGuardsTrip) {
  for (int which = 0; which < 4; ++which) {
    Bed b = makeBed(3, 3, 2, 5);
    b.config.domain_lo = Eigen::Vector3d(-0.1, -0.1, -0.1);
    b.config.domain_hi = Eigen::Vector3d(0.2, 0.2, 0.2);
    auto dem = build(b);
    dem->step();
    if (which == 0) dem->particles().velocity[3] = {30, 0, 0};
    if (which == 1) dem->particles().position[3] = {0.25, 0.0, 0.0};
    if (which == 2) dem->particles().velocity[3] = {std::nan(""), 0, 0};
    if (which == 3) {
      dem->particles().velocity[3] = {0, 0, 3.0};  // energy from nowhere: no budget reset
    } else {
      dem->resetEnergyBudget();
    }
    try {
      dem->step();
      ADD_FAILURE() << "guard " << which << " did not trip";
    } catch (const SimulationError& e) {
      const std::string m = e.what();
      const char* expect[] = {"above max_speed_m_s", "left the domain", "non-finite",
                              "exceeds the energy put in"};
      EXPECT_NE(m.find(expect[which]), std::string::npos) << m;
    }
    EXPECT_EQ(dem->stepCount(), 0);  // back at the checkpoint taken before the first step
  }
}

TEST(DemEngine, ASphereTakenAwayFromTheWallsForgetsItsWallContactsAndTheOthersKeepTheirs) {
  auto dem = build(makeBed(6, 6, 4, 3));
  for (int s = 0; s < 1500; ++s) dem->step();
  const auto contactsOf = [&](unsigned id) {
    const Particles& p = dem->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.id[i] == id) return dem->state().surface_history.contacts(i).size();
    return std::size_t(1000);
  };
  // Two spheres on the floor; the first is lifted far above the sand, away from every wall.
  std::vector<unsigned> on_walls;
  for (std::size_t i = 0; i < dem->particles().size() && on_walls.size() < 2; ++i)
    if (!dem->state().surface_history.contacts(i).empty()) on_walls.push_back(dem->particles().id[i]);
  ASSERT_EQ(on_walls.size(), 2u);
  for (std::size_t i = 0; i < dem->particles().size(); ++i)
    if (dem->particles().id[i] == on_walls[0]) {
      dem->particles().position[i] = Eigen::Vector3d(0.045, 0.045, 0.6);
      dem->particles().velocity[i].setZero();
    }
  dem->resetEnergyBudget();
  const int builds = dem->neighbors().builds();
  dem->step();
  ASSERT_GT(dem->neighbors().builds(), builds);  // it moved past half the skin: lists made again
  EXPECT_EQ(contactsOf(on_walls[0]), 0u);        // no list names it: its wall contact has ended
  EXPECT_GE(contactsOf(on_walls[1]), 1u);        // still on the floor
  // And steps later (the lists not made again), still nothing.
  for (int s = 0; s < 20; ++s) dem->step();
  EXPECT_EQ(contactsOf(on_walls[0]), 0u);
  EXPECT_GE(contactsOf(on_walls[1]), 1u);
}

TEST(DemEngine, ASphereThawedAwayFromTheWallsForgetsTheContactsItKeptWhileFrozen) {
  // The bin moves away from spheres frozen by the region: they keep their wall contacts while frozen,
  // and forget them once the region is gone, as the active spheres did when the bin left.
  auto dem = build(makeBed(6, 6, 4, 4));
  for (int s = 0; s < 1500; ++s) dem->step();
  dem->setActiveRegion(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.045, 1, 1)));
  dem->step();
  const auto withContacts = [&](bool active) {
    int count = 0;
    for (std::size_t i = 0; i < dem->particles().size(); ++i)
      if ((dem->particles().position[i].x() < 0.045) == active)
        count += !dem->state().surface_history.contacts(i).empty();
    return count;
  };
  ASSERT_GT(withContacts(false), 2);
  MeshSurface& bin = *dem->surface(0).surface;
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.translation() = Eigen::Vector3d(0, 0, -1);
  bin.setMotion(away, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  dem->step();
  EXPECT_EQ(withContacts(true), 0);   // the bin is gone: no list names them
  EXPECT_GT(withContacts(false), 2);  // frozen: kept
  dem->clearActiveRegion();
  dem->resetEnergyBudget();
  dem->step();
  EXPECT_EQ(withContacts(true) + withContacts(false), 0);
}

TEST(DemEngine, RestartFromAStateFileIsBitExact) {
  const Bed b = withRollingSprings(makeBed(6, 6, 5, 6));  // all the history a contact has
  auto a = build(b);
  for (int s = 0; s < 1500; ++s) a->step();
  int loaded_springs = 0, loaded_wall_springs = 0;
  for (const auto& m : a->state().pair_rolling) loaded_springs += m.norm() > 0.0;
  for (std::size_t i = 0; i < a->particles().size(); ++i)
    for (const auto& h : a->state().surface_history.contacts(i))
      loaded_wall_springs += h.rolling_nm.norm() > 0.0;
  EXPECT_GT(loaded_springs, 5);  // the lattice is still falling in: few contacts yet
  EXPECT_GT(loaded_wall_springs, 2);
  const std::string path = ::testing::TempDir() + "dem_state.bin";
  saveDemState(path, *a, "bed-v1");
  auto c = build(b);
  c->setState(loadDemState(path, "bed-v1"));
  for (int s = 0; s < 1500; ++s) {
    a->step();
    c->step();
  }
  ASSERT_EQ(a->particles().size(), c->particles().size());
  for (std::size_t i = 0; i < a->particles().size(); ++i) {
    ASSERT_EQ(a->particles().position[i], c->particles().position[i]) << i;
    ASSERT_EQ(a->particles().angular_velocity[i], c->particles().angular_velocity[i]) << i;
  }
  EXPECT_THROW(loadDemState(path, "bed-v2"), Error);
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(path, std::ios::binary) << data.substr(0, data.size() / 2);
  try {
    loadDemState(path, "bed-v1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(DemEngine, AStateFileWhoseNeighbourRowsAreOutOfOrderIsRefused) {
  // Rows that overlap (offsets not ascending) with the right total: the checksum is good, the lengths
  // agree, and only the order of the offsets tells; a loop over such rows would run outside the list.
  auto a = build(makeBed(6, 6, 5, 6));
  for (int s = 0; s < 1500; ++s) a->step();  // (the lattice has fallen in: the list has rows)
  DemState st = a->state();
  std::vector<int> offsets = st.neighbors.offsets();
  std::size_t i = 1;
  while (i + 1 < offsets.size() && offsets[i] == offsets[i + 1]) ++i;
  ASSERT_LT(i + 1, offsets.size());
  std::swap(offsets[i], offsets[i + 1]);
  st.neighbors.restore(offsets, st.neighbors.neighborArray(), st.neighbors.builtAt(),
                       st.neighbors.slabStarts());
  a->setState(st);
  const std::string path = ::testing::TempDir() + "dem_state_bad_rows.bin";
  saveDemState(path, *a, "bed-v1");
  try {
    loadDemState(path, "bed-v1");
    FAIL() << "rows out of order were loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("neighbour list rows out of order at particle " + std::to_string(i)),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(DemEngine, AStateFileWhoseSlabStartsAreBadIsRefused) {
  // The slab starts split the particles among the pair loop's phases and the threads: starts out of
  // order or not spanning the particles would send a loop outside the arrays.
  auto a = build(makeBed(6, 6, 5, 6));
  for (int s = 0; s < 1500; ++s) a->step();
  const DemState good = a->state();
  const std::vector<int> slabs = good.neighbors.slabStarts();
  ASSERT_GE(slabs.size(), 4u);
  std::vector<int> descending = slabs;
  std::size_t k = 1;
  while (k + 1 < descending.size() && descending[k] == descending[k + 1]) ++k;
  ASSERT_LT(k + 1, descending.size());
  std::swap(descending[k], descending[k + 1]);
  std::vector<int> short_of_n = slabs;
  short_of_n.back() -= 1;
  const std::string path = ::testing::TempDir() + "dem_state_bad_slabs.bin";
  for (const auto& [bad, message] :
       {std::make_pair(descending, "slab starts out of order at slab " + std::to_string(k)),
        std::make_pair(short_of_n, std::string("slab starts do not span the"))}) {
    DemState st = good;
    st.neighbors.restore(st.neighbors.offsets(), st.neighbors.neighborArray(), st.neighbors.builtAt(), bad);
    a->setState(st);
    saveDemState(path, *a, "bed-v1");
    try {
      loadDemState(path, "bed-v1");
      ADD_FAILURE() << "bad slab starts were loaded: " << message;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  std::remove(path.c_str());
}

TEST(DemEngine, AStateFileWithCorruptValuesIsRefused) {
  // Values a checksum cannot vouch for (a file written by another program, or edited): each is
  // refused with what is wrong and where, before the engine runs on it.
  auto a = build(makeBed(6, 6, 5, 6));
  for (int s = 0; s < 1500; ++s) a->step();
  const DemState good = a->state();
  std::size_t owner = 0;
  while (owner < good.surface_history.size() && good.surface_history.contacts(owner).empty()) ++owner;
  ASSERT_LT(owner, good.surface_history.size());
  const std::string path = ::testing::TempDir() + "dem_state_corrupt.bin";
  auto refused = [&](DemState st, const std::string& message) {
    a->setState(std::move(st));
    saveDemState(path, *a, "bed-v1");
    try {
      loadDemState(path, "bed-v1");
      ADD_FAILURE() << "loaded a state with " << message;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  DemState st = good;
  st.particles.radius[3] = -1.0;
  refused(st, "particle 3 has a radius, mass or inertia that is not positive");
  st = good;
  st.particles.velocity[4].x() = NAN;
  refused(st, "particle 4 has a non-finite position or velocity");
  st = good;
  std::vector<SurfaceContactState> c = st.surface_history.contacts(owner);
  c[0].surface = -2;
  st.surface_history.store(owner, c);
  refused(st, "a corrupt surface contact of particle " + std::to_string(owner));
  st = good;
  st.neighbors.restore({}, {}, {}, good.neighbors.slabStarts());
  refused(st, "a neighbour list without rows");
  // A length past the file's end is refused before anything is allocated for it.
  ByteWriter w;
  w.str("dem");
  w.str("bed-v1");
  w.f64(0.0);
  w.i64(0);
  w.f64(0.0);
  w.u64(std::uint64_t(1) << 40);
  writeStateFile(path, w.bytes());
  try {
    loadDemState(path, "bed-v1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("corrupt array length 1099511627776"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(DemEngine, MemoryPerParticleIsWellUnderAKilobyte) {
  const Bed b = makeBed(10, 10, 10, 7);
  auto dem = build(b);
  for (int s = 0; s < 2000; ++s) dem->step();
  EXPECT_GT(dem->bytesPerParticle(), 100.0);
  EXPECT_LT(dem->bytesPerParticle(), 600.0);
}

TEST(DemEngine, AnActiveRegionOverEverythingChangesNothing) {
  const Bed b = makeBed(12, 8, 8, 4);
  auto plain = build(b), region = build(b);
  region->setActiveRegion(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 2)));
  for (int s = 0; s < 600; ++s) {
    plain->step();
    region->step();
  }
  EXPECT_EQ(region->activeCount(), b.spheres.size());
  const auto a = positionsByInput(*plain, {}), c = positionsByInput(*region, {});
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], c[i]) << "sphere " << i;
}

TEST(DemEngine, ARegionOfTwoBoxesMovesTheSandInEitherAndHoldsTheSandBetween) {
  const Bed b = makeBed(12, 8, 8, 5);
  auto dem = build(b);
  for (int s = 0; s < 2000; ++s) dem->step();
  // The bed spans x in about [0, 0.19]: a box over each end, none over the middle.
  const Eigen::AlignedBox3d front(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(0.05, 1, 2)),
      back(Eigen::Vector3d(0.14, -1, -1), Eigen::Vector3d(1, 1, 2));
  dem->setActiveRegions({front, Eigen::AlignedBox3d(), back});  // (an empty box is left out)
  dem->step();
  const Particles& p = dem->particles();
  std::size_t inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    inside += front.contains(p.position[i]) || back.contains(p.position[i]);
  EXPECT_EQ(dem->activeCount(), inside);
  EXPECT_GT(inside, 100u);
  EXPECT_LT(inside, p.size() - 100);
  const std::vector<Eigen::Vector3d> before = positionsByInput(*dem, {});
  for (int s = 0; s < 300; ++s) dem->step();
  const std::vector<Eigen::Vector3d> after = positionsByInput(*dem, {});
  int held = 0, moved = 0;
  for (std::size_t k = 0; k < before.size(); ++k) {
    const bool between = before[k].x() > 0.05 && before[k].x() < 0.14;
    if (between) {
      ++held;
      EXPECT_EQ(after[k], before[k]) << "a sphere between the boxes moved";
    } else if (after[k] != before[k]) {
      ++moved;
    }
  }
  EXPECT_GT(held, 100);
  EXPECT_GT(moved, 100);
  // No box left: every sphere moves.
  dem->setActiveRegions({Eigen::AlignedBox3d()});
  dem->step();
  EXPECT_EQ(dem->activeCount(), p.size());
}

TEST(DemEngine, FrozenParticlesHoldStillAndCarryOnWhenTheRegionReachesThem) {
  const Bed b = makeBed(12, 8, 8, 5);
  auto dem = build(b);
  for (int s = 0; s < 20000; ++s) dem->step();  // the spheres have landed and nearly settled
  double v_settled = 0;
  for (const auto& v : dem->particles().velocity) v_settled = std::max(v_settled, v.norm());
  const double x_cut = 0.5 * (0.008 + 0.0155 * 11);
  dem->setActiveRegion(Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(x_cut, 1, 2)));
  dem->step();
  const std::vector<Eigen::Vector3d> before = positionsByInput(*dem, {});
  const std::size_t active = dem->activeCount();
  EXPECT_GT(active, 0u);
  EXPECT_LT(active, b.spheres.size());
  for (int s = 0; s < 500; ++s) dem->step();
  const std::vector<Eigen::Vector3d> after = positionsByInput(*dem, {});
  const Particles& p = dem->particles();
  int moved = 0, frozen = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int k = p.id[i];
    if (before[k].x() > x_cut && after[k].x() > x_cut) {  // outside all along
      ++frozen;
      EXPECT_EQ(after[k], before[k]) << "a frozen sphere moved";
      EXPECT_EQ(p.velocity[i], Eigen::Vector3d::Zero());
    } else if (after[k] != before[k]) {
      ++moved;
    }
  }
  EXPECT_GT(frozen, 100);
  EXPECT_GT(moved, 100);
  // The region lifted: the frozen part carries on from its kept contacts without a jolt.
  dem->clearActiveRegion();
  for (int s = 0; s < 500; ++s) dem->step();
  EXPECT_EQ(dem->activeCount(), b.spheres.size());
  double v_max = 0;
  for (const auto& v : dem->particles().velocity) v_max = std::max(v_max, v.norm());
  EXPECT_LT(v_max, std::max(2.0 * v_settled, 0.02)) << "settled at " << v_settled << " m/s";
}

TEST(DemEngine, AGrainThrownOutOfTheDomainStopsTheRunOrIsRemovedWhenAsked) {
  for (bool remove : {false, true}) {
    Bed b = withRollingSprings(makeBed(6, 6, 4, 8));
    b.config.domain_lo = Eigen::Vector3d(-0.05, -0.05, -0.05);
    b.config.domain_hi = Eigen::Vector3d(0.15, 0.15, 0.2);
    b.config.guards.remove_escaped = remove;
    auto dem = build(b);
    for (int s = 0; s < 2000; ++s) dem->step();
    const std::size_t n = dem->particles().size();
    // Throw the highest grain straight up, out of the top of the domain.
    std::size_t top = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (dem->particles().position[i].z() > dem->particles().position[top].z()) top = i;
    const std::uint32_t thrown = dem->particles().id[top];
    dem->particles().velocity[top] = Eigen::Vector3d(0, 0, 3.0);
    const double thrown_energy = 0.5 * dem->particles().mass[top] * 9.0;
    dem->resetEnergyBudget();
    if (!remove) {
      try {
        for (int s = 0; s < 10000; ++s) dem->step();
        FAIL() << "the grain left without a word";
      } catch (const SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find("particle " + std::to_string(thrown) + " left the domain"),
                  std::string::npos)
            << e.what();
        EXPECT_EQ(dem->particles().size(), n);  // the last good state, everyone in it
      }
      continue;
    }
    for (int s = 0; s < 10000; ++s) dem->step();
    EXPECT_EQ(dem->removedCount(), 1u);
    ASSERT_EQ(dem->particles().size(), n - 1);
    for (auto id : dem->particles().id) EXPECT_NE(id, thrown);
    int springs = 0;
    for (const auto& m : dem->state().pair_rolling) springs += m.norm() > 0.0;
    EXPECT_GT(springs, 5);  // the others kept their contact history through the removal
    EXPECT_LT(dem->particles().kineticEnergy(), 0.2 * thrown_energy);  // it took its energy with it
  }
}

// A grain pressed into a soft plate past max_surface_overlap_fraction (held by a stiff load, as the
// sand holds one against the seed's 2 MPa wheel) stops the run with the guard's message, or is removed
// when asked; below the limit nothing happens.
TEST(DemEngine, AGrainPressedThroughASurfaceStopsTheRunOrIsRemovedWhenAsked) {
  for (bool remove : {false, true}) {
    DemConfig c;
    c.particle_material = Material{1e8, 0.3, 2400.0};
    c.gravity_m_s2 = Eigen::Vector3d(0.0, 0.0, -9.81);
    c.time_step_s = 1e-5;
    c.guards.max_surface_overlap_fraction = 0.5;
    c.guards.max_energy_gain_fraction = 1e6;  // the push below does work the budget does not see
    c.guards.remove_escaped = remove;
    DemSystem dem(c);
    // A soft floor (2 MPa, the seed's wheel) and a grain pushed down into it at 0.5 m/s.
    dem.addSurface(
        std::make_shared<MeshSurface>("soft", makeRectangleMesh(-0.05, 0.05, -0.05, 0.05, 0.0, 2, 2), 0),
        Material{2e6, 0.49, 1800.0}, ContactPairParams{});
    dem.particles().add(Eigen::Vector3d(0.0, 0.0, 0.0059), 0.006, 2400.0);
    dem.particles().add(Eigen::Vector3d(0.03, 0.0, 0.0059), 0.006, 2400.0);  // a bystander resting on it
    const std::uint32_t pushed = dem.particles().id[0];
    auto press = [&] {
      for (std::size_t i = 0; i < dem.particles().size(); ++i)
        if (dem.particles().id[i] == pushed) dem.particles().velocity[i] = Eigen::Vector3d(0.0, 0.0, -0.5);
    };
    // 0.5 m/s for 400 steps is 2 mm: a third of the radius, within the guard.
    for (int s = 0; s < 400; ++s) {
      press();
      ASSERT_NO_THROW(dem.step()) << s;
    }
    EXPECT_EQ(dem.removedCount(), 0u);
    if (!remove) {
      try {
        for (int s = 0; s < 2000; ++s) {
          press();
          dem.step();
        }
        FAIL() << "the grain went through the surface without a word";
      } catch (const SimulationError& e) {
        EXPECT_NE(std::string(e.what()).find("overlaps a surface"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("sphere " + std::to_string(pushed)), std::string::npos)
            << e.what();
        EXPECT_EQ(dem.particles().size(), 2u);
      }
      continue;
    }
    for (int s = 0; s < 2000 && dem.particles().size() == 2; ++s) {
      press();
      dem.step();
    }
    EXPECT_EQ(dem.removedCount(), 1u);
    ASSERT_EQ(dem.particles().size(), 1u);
    EXPECT_NE(dem.particles().id[0], pushed);
    for (int s = 0; s < 100; ++s) dem.step();  // the bystander carries on
    EXPECT_EQ(dem.particles().size(), 1u);
  }
}

// Removing particles on purpose (the grains a tool set into the bed displaces): they go, every other
// pair keeps its springs exactly, the guards' removal count is not touched, and the run carries on.
TEST(DemEngine, RemovingParticlesKeepsEveryOtherContactsHistory) {
  auto dem = build(withRollingSprings(makeBed(6, 6, 4, 8)));
  for (int s = 0; s < 2000; ++s) dem->step();
  // Springs by the pair's ids, in the order (smaller id, larger id).
  auto springs = [](const DemSystem& d) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, Eigen::Vector3d> out;
    const Particles& p = d.particles();
    const NeighborList& nl = d.neighbors();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = nl.begin(i); k < nl.begin(i + 1); ++k) {
        const std::uint32_t a = p.id[i], b = p.id[std::size_t(nl.neighbor(k))];
        const Eigen::Vector3d s = d.state().pair_rolling[std::size_t(k)];
        if (s.squaredNorm() > 0.0) out[{std::min(a, b), std::max(a, b)}] = a < b ? s : Eigen::Vector3d(-s);
      }
    return out;
  };
  const auto before = springs(*dem);
  const Particles& p = dem->particles();
  std::vector<std::uint8_t> drop(p.size(), 0);
  std::set<std::uint32_t> gone;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.position[i].x() < 0.03) {  // a slice at one wall
      drop[i] = 1;
      gone.insert(p.id[i]);
    }
  const std::size_t n = p.size();
  ASSERT_GT(gone.size(), 10u);
  EXPECT_EQ(dem->removeParticles(drop), gone.size());
  EXPECT_EQ(dem->particles().size(), n - gone.size());
  EXPECT_EQ(dem->removedCount(), 0u);
  for (auto id : dem->particles().id) EXPECT_EQ(gone.count(id), 0u);
  const auto after = springs(*dem);
  int kept = 0;
  for (const auto& [pair, s] : before) {
    if (gone.count(pair.first) || gone.count(pair.second)) continue;
    const auto it = after.find(pair);
    ASSERT_NE(it, after.end()) << pair.first << "-" << pair.second;
    EXPECT_EQ(it->second, s);
    ++kept;
  }
  EXPECT_GT(kept, 20);
  for (int s = 0; s < 500; ++s) dem->step();  // the rest slumps into the gap and carries on
  EXPECT_EQ(dem->particles().size(), n - gone.size());
  EXPECT_THROW(dem->removeParticles(std::vector<std::uint8_t>(3, 0)), Error);
}
