// Sleeping (DemConfig::sleep): a bed at rest falls asleep, a plate pressed into it wakes the sand it
// reaches and feels the force it would feel awake; nothing changes while particles move.
#include <gtest/gtest.h>

#include <functional>

#include "../mesh_distance.h"
#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/dem/dem_system.h"

using namespace fedem_terramechanics::core;

namespace {
const Eigen::Vector3d kLo(0.0, 0.0, 0.0), kHi(0.12, 0.12, 0.06);

DemConfig sand(bool sleep) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2400.0};
  c.particle_contact.friction = 0.5;
  c.particle_contact.restitution = 0.3;
  c.particle_contact.rolling_friction = 0.3;
  c.particle_contact.rolling_model = RollingModel::kElasticPlastic;
  c.time_step_s = 1.5e-5;
  c.domain_lo = kLo - Eigen::Vector3d::Constant(0.05);
  c.domain_hi = kHi + Eigen::Vector3d::Constant(0.1);
  c.guards.max_overlap_fraction = 0.3;
  c.sleep.enabled = sleep;
  c.sleep.rest_steps = 300;
  c.sleep.speed_m_s = 0.005;
  c.sleep.wake_distance_m = 0.01;
  return c;
}

// A small bed in an open box, settled for at least 0.3 s without sleeping; its state is the start of
// each run.
const DemState& settledBed() {
  static const DemState state = [] {
    BedGenerationConfig g;
    g.box_lo = kLo;
    g.box_hi = kHi;
    g.seed = 5;
    DemSystem dem(sand(false));
    dem.addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(kLo, kHi, 4), 0),
                   Material{7.5e10, 0.3, 2400}, ContactPairParams{});
    for (const auto& s : generateHierarchicalBed(g).spheres)
      dem.particles().add(s.position_m, s.radius_m, 2400.0);
    // Settled means every sphere slower than a fifth of the sleep speed, whichever engine build
    // steps it (the builds round differently, so a bed's last rattling grain stops at another time).
    const auto fastest = [&dem] {
      double v = 0.0;
      for (const auto& u : dem.particles().velocity) v = std::max(v, u.norm());
      return v;
    };
    for (int k = 0; k < 20000 || (fastest() > 0.001 && k < 100000); ++k) dem.step();
    return dem.state();
  }();
  return state;
}

struct Bin {
  DemSystem dem;
  int plate = -1;
  explicit Bin(const DemConfig& c) : dem(c) {
    dem.addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(kLo, kHi, 4), 0),
                   Material{7.5e10, 0.3, 2400}, ContactPairParams{});
    // A plate 6 cm square above the middle of the bed, its lower face at z = 0 of its frame.
    plate = dem.addSurface(
        std::make_shared<MeshSurface>("plate", makeRectangleMesh(-0.03, 0.03, -0.03, 0.03, 0.0, 4, 4), 1),
        Material{7.5e10, 0.3, 2400}, ContactPairParams{});
    dem.setState(settledBed());
  }
  double top() const {
    double z = 0.0;
    for (std::size_t i = 0; i < dem.particles().size(); ++i)
      if (std::abs(dem.particles().position[i].x() - 0.06) < 0.03 &&
          std::abs(dem.particles().position[i].y() - 0.06) < 0.03)
        z = std::max(z, dem.particles().position[i].z() + dem.particles().radius[i]);
    return z;
  }
  // Holds the plate at height z (no motion) or moves it down at speed v from z.
  void placePlate(double z, double v) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.06, 0.06, z);
    dem.surface(plate).surface->setMotion(pose, Eigen::Vector3d(0, 0, -v), Eigen::Vector3d::Zero());
  }
};

// Presses the plate from just above the bed's top `depth` into it at 0.1 m/s; returns the plate's mean
// vertical force over the second half of the press (a few grains carry a shallow plate, so the force
// at one instant scatters by a factor of two between beds that differ by a rounding).
double press(Bin& bin, double depth, std::size_t* woken_min = nullptr) {
  const double dt = bin.dem.config().time_step_s, v = 0.1;
  const double z0 = bin.top() + 0.003;
  std::size_t least = bin.dem.particles().size();
  const int steps = int((depth + 0.003) / (v * dt));
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k <= steps; ++k) {
    bin.placePlate(z0 - v * dt * k, v);
    bin.dem.step();
    least = std::min(least, bin.dem.sleepingCount());
    if (2 * k > steps) {
      sum += bin.dem.surface(bin.plate).force_n.z();
      ++n;
    }
  }
  if (woken_min) *woken_min = least;
  return sum / n;
}
}  // namespace

TEST(Sleep, ABedAtRestFallsAsleepAndCostsNothingToHoldStill) {
  Bin bin(sand(true));
  bin.placePlate(0.2, 0.0);  // far above, still: it wakes nobody
  const std::size_t n = bin.dem.particles().size();
  ASSERT_GT(n, 150u);
  for (int k = 0; k < 400; ++k) bin.dem.step();
  // Every sphere of a settled bed is slower than 5 mm/s: after 300 steps at rest all sleep.
  EXPECT_EQ(bin.dem.sleepingCount(), n);
  EXPECT_EQ(bin.dem.activeCount(), 0u);
  const Eigen::Vector3d x = bin.dem.particles().position[0];
  for (int k = 0; k < 100; ++k) bin.dem.step();
  EXPECT_EQ(bin.dem.particles().position[0], x);  // held still
}

TEST(Sleep, APlatePressedIntoASleepingBedWakesItAndFeelsWhatTheAwakeBedGives) {
  Bin asleep(sand(true)), awake(sand(false));
  asleep.placePlate(0.2, 0.0);
  awake.placePlate(0.2, 0.0);
  for (int k = 0; k < 400; ++k) {
    asleep.dem.step();
    awake.dem.step();
  }
  ASSERT_EQ(asleep.dem.sleepingCount(), asleep.dem.particles().size());
  std::size_t least_asleep = 0;
  const double f_asleep = press(asleep, 0.008, &least_asleep);
  const double f_awake = press(awake, 0.008);
  // The moving plate wakes the sand near it (and the sand it pushes wakes its neighbours).
  EXPECT_LT(least_asleep, asleep.dem.particles().size() / 2) << "still asleep: " << least_asleep;
  std::printf(
      "plate from 4 to 8 mm: mean %.2f N asleep, %.2f N awake; fewest asleep while pressing %zu of %zu\n",
      f_asleep, f_awake, least_asleep, asleep.dem.particles().size());
  EXPECT_GT(f_awake, 5.0);
  EXPECT_NEAR(f_asleep, f_awake, 0.25 * f_awake) << "asleep " << f_asleep << " N, awake " << f_awake << " N";
}

TEST(Sleep, AMovingSurfaceKeepsAwakeTheSandNearItNotAllTheSandInItsBox) {
  // The plate tilted 45 degrees, its low edge just above the bed: its box, grown by the reach, takes
  // in the top layer all along the plate, but only the sand under the low edge is within the reach.
  Bin bin(sand(true));
  bin.placePlate(0.2, 0.0);
  for (int k = 0; k < 400; ++k) bin.dem.step();
  ASSERT_EQ(bin.dem.sleepingCount(), bin.dem.particles().size());
  const Particles& p = bin.dem.particles();
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double reach = bin.dem.config().sleep.wake_distance_m + r_max;
  const double half = 0.03 * M_SQRT1_2;  // the plate's half height, tilted
  Eigen::Isometry3d pose(Eigen::AngleAxisd(0.25 * M_PI, Eigen::Vector3d::UnitY()));
  pose.translation() = Eigen::Vector3d(0.06, 0.06, bin.top() + 0.3 * reach + half);
  MeshSurface& plate = *bin.dem.surface(bin.plate).surface;
  plate.setMotion(pose, Eigen::Vector3d(1e-6, 0.0, 0.0), Eigen::Vector3d::Zero());  // moving, barely
  for (int k = 0; k < 400; ++k) bin.dem.step();
  Eigen::AlignedBox3d box = plate.worldBounds();
  box.min().array() -= reach;
  box.max().array() += reach;
  const WakeZone zone(plate, reach);
  const double far = reach + std::sqrt(3.0) * zone.cellSize();
  const std::vector<std::uint32_t> rest = bin.dem.runCounters().rest_steps;
  const std::uint32_t asleep = std::uint32_t(bin.dem.config().sleep.rest_steps);
  int near = 0, far_in_box_asleep = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = test_support::distanceToMesh(plate.mesh(), pose.inverse() * p.position[i]);
    if (d <= reach) {
      ++near;
      EXPECT_LT(rest[i], asleep) << "sphere " << i << " " << d << " m from the plate sleeps";
    } else if (d > far && box.contains(p.position[i])) {
      far_in_box_asleep += rest[i] >= asleep;
    }
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(far_in_box_asleep, 10);
}

TEST(Sleep, NothingChangesWhileEveryParticleMoves) {
  // A thrown bed: nobody is at rest, so the run with sleeping is the run without it, bit for bit.
  DemState thrown = settledBed();
  for (auto& v : thrown.particles.velocity) v = Eigen::Vector3d(0.0, 0.0, 0.5);
  Bin a(sand(true)), b(sand(false));
  a.dem.setState(thrown);
  b.dem.setState(thrown);
  a.dem.resetEnergyBudget();  // the throw is energy put in
  b.dem.resetEnergyBudget();
  a.placePlate(0.5, 0.0);
  b.placePlate(0.5, 0.0);
  for (int k = 0; k < 200; ++k) {
    a.dem.step();
    b.dem.step();
  }
  EXPECT_EQ(a.dem.sleepingCount(), 0u);
  for (std::size_t i = 0; i < a.dem.particles().size(); ++i)
    ASSERT_EQ(a.dem.particles().position[i], b.dem.particles().position[i]) << i;
}

TEST(Sleep, ItsSettingsAreValidatedByName) {
  DemConfig c = sand(true);
  c.sleep.rest_steps = 0;
  c.sleep.speed_m_s = -1.0;
  ValidationReport r;
  DemConfig d = sand(true);
  d.sleep.wake_speed_m_s = 0.5 * d.sleep.speed_m_s;  // would wake what it has just put to sleep
  d.validate("terrain.dem", r);
  c.validate("terrain.dem", r);
  std::string all;
  for (const auto& p : r.problems()) all += p + "\n";
  EXPECT_NE(all.find("terrain.dem.sleep.rest_steps"), std::string::npos) << all;
  EXPECT_NE(all.find("terrain.dem.sleep.speed_m_s"), std::string::npos) << all;
  EXPECT_NE(all.find("terrain.dem.sleep.wake_speed_m_s"), std::string::npos) << all;
}

namespace {
// Every 100 steps of a run of `steps`: the counts, the energy put in and the state of every sphere
// with its sleep counter. `scene(k)` sets the surfaces and the region before step k.
std::vector<double> trace(Bin& bin, int steps, const std::function<void(int)>& scene,
                          std::size_t& least_active, std::size_t& most_asleep) {
  std::vector<double> out;
  least_active = bin.dem.particles().size();
  most_asleep = 0;
  for (int k = 0; k < steps; ++k) {
    scene(k);
    bin.dem.step();
    least_active = std::min(least_active, bin.dem.activeCount());
    most_asleep = std::max(most_asleep, bin.dem.sleepingCount());
    if (k % 100) continue;
    const Particles& p = bin.dem.particles();
    out.insert(out.end(), {double(bin.dem.activeCount()), double(bin.dem.sleepingCount()),
                           bin.dem.state().energy_in_j, bin.dem.surface(bin.plate).force_n.x()});
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const auto* a : {&p.position, &p.velocity, &p.angular_velocity, &p.force, &p.torque})
        out.insert(out.end(), (*a)[i].data(), (*a)[i].data() + 3);
    for (std::uint32_t r : bin.dem.runCounters().rest_steps) out.push_back(r);
  }
  return out;
}

// The plate dragged 2 mm deep into and through a bed that has fallen asleep, the active region (5 cm
// either side) following it; with `second_box`, the region is also a box 3 cm long that comes the
// other way at half the plate's speed (the two meet and part).
std::vector<double> dragTrace(bool skip_resting, std::size_t& least_active, std::size_t& most_asleep,
                              bool second_box = false) {
  DemConfig c = sand(true);
  c.sleep.wake_distance_m = 0.001;  // the sand the plate pushes wakes the sleepers it meets
  Bin bin(c);
  bin.dem.setSkipRestingSlabs(skip_resting);
  bin.placePlate(0.2, 0.0);
  for (int k = 0; k < 400; ++k) bin.dem.step();
  const double dt = bin.dem.config().time_step_s, v = 0.2, z = bin.top() - 0.002;
  const auto scene = [&](int k) {
    const double x = -0.02 + v * dt * k;  // from over the bed's edge
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(x, 0.06, z);
    bin.dem.surface(bin.plate).surface->setMotion(pose, Eigen::Vector3d(v, 0, 0), Eigen::Vector3d::Zero());
    const Eigen::AlignedBox3d near(Eigen::Vector3d(x - 0.05, -1, -1), Eigen::Vector3d(x + 0.05, 1, 1));
    const double x2 = 0.2 - 0.5 * v * dt * k;
    const Eigen::AlignedBox3d other(Eigen::Vector3d(x2 - 0.015, -1, -1), Eigen::Vector3d(x2 + 0.015, 1, 1));
    if (second_box)
      bin.dem.setActiveRegions({near, other});
    else
      bin.dem.setActiveRegion(near);
  };
  return trace(bin, 6000, scene, least_active, most_asleep);
}

// Three grains dropped onto a bed asleep, 4 cm apart: each wakes the sleepers it hits, with asleep
// sand between them and on either side; nothing else moves.
std::vector<double> dropTrace(bool skip_resting, std::size_t& least_active, std::size_t& most_asleep) {
  Bin bin(sand(true));
  bin.dem.setSkipRestingSlabs(skip_resting);
  bin.placePlate(0.2, 0.0);
  for (int k = 0; k < 400; ++k) bin.dem.step();
  DemState s = bin.dem.state();
  DemSystem::RunCounters counters = bin.dem.runCounters();
  const double top = bin.top();
  for (int k = 0; k < 3; ++k) {
    s.particles.add(Eigen::Vector3d(0.02 + 0.04 * k, 0.03 + 0.02 * k, top + 0.02), 0.005, 2400.0);
    counters.rest_steps.push_back(0);
  }
  s.forces_valid = false;
  bin.dem.setState(s);
  bin.dem.restoreRunCounters(counters);
  bin.dem.resetEnergyBudget();
  return trace(
      bin, 6000, [](int) {}, least_active, most_asleep);
}
}  // namespace

TEST(Sleep, SkippingTheRestingSlabsChangesNothing) {
  // The region and the plate move across a bed mostly asleep: slabs wake, fall asleep, leave and
  // enter the region. Looking only where a flag can change gives every step's flags, forces and
  // states of looking at every sphere, bit for bit.
  std::size_t least_active = 0, most_asleep = 0, least_active_all = 0, most_asleep_all = 0;
  const std::vector<double> all = dragTrace(false, least_active_all, most_asleep_all);
  const std::vector<double> skipping = dragTrace(true, least_active, most_asleep);
  EXPECT_GT(most_asleep, 0u);  // the run had sleepers, and spheres outside the region
  EXPECT_GT(least_active, 0u);
  ASSERT_EQ(skipping.size(), all.size());
  for (std::size_t k = 0; k < all.size(); ++k) ASSERT_EQ(skipping[k], all[k]) << "entry " << k;
}

TEST(Sleep, SkippingTheRestingSlabsChangesNothingWithARegionOfTwoBoxes) {
  std::size_t least_active = 0, most_asleep = 0, least_active_all = 0, most_asleep_all = 0;
  const std::vector<double> all = dragTrace(false, least_active_all, most_asleep_all, true);
  const std::vector<double> skipping = dragTrace(true, least_active, most_asleep, true);
  EXPECT_GT(most_asleep, 0u);
  EXPECT_GT(least_active, 0u);
  ASSERT_EQ(skipping.size(), all.size());
  for (std::size_t k = 0; k < all.size(); ++k) ASSERT_EQ(skipping[k], all[k]) << "entry " << k;
}

TEST(Sleep, SkippingTheRestingSlabsChangesNothingWhereGrainsWakeTheirNeighbours) {
  std::size_t least_active = 0, most_asleep = 0, least_active_all = 0, most_asleep_all = 0;
  const std::vector<double> all = dropTrace(false, least_active_all, most_asleep_all);
  const std::vector<double> skipping = dropTrace(true, least_active, most_asleep);
  EXPECT_LT(least_active, 40u);  // the bed asleep but the dropped grains
  EXPECT_GT(most_asleep, 100u);
  ASSERT_EQ(skipping.size(), all.size());
  for (std::size_t k = 0; k < all.size(); ++k) ASSERT_EQ(skipping[k], all[k]) << "entry " << k;
}
