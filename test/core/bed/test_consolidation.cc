// Consolidation of a generated bed, and beds as files.
#include <gtest/gtest.h>

#include <fstream>

#include "fedem_terramechanics/core/bed/bed_file.h"
#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation.h"

using namespace fedem_terramechanics::core;

namespace {
struct SmallBin {
  DemConfig dem;
  BedGenerationConfig gen;
  SmallBin() {
    gen.box_hi = Eigen::Vector3d(0.1, 0.08, 0.06);
    dem.particle_material = Material{1e7, 0.3, 2400};
    dem.particle_contact.friction = 0.5;
    dem.particle_contact.restitution = 0.3;
    dem.time_step_s = 2e-5;
    dem.domain_lo = gen.box_lo - Eigen::Vector3d::Constant(0.05);
    dem.domain_hi = gen.box_hi + Eigen::Vector3d::Constant(0.05);
  }
  std::unique_ptr<DemSystem> build(const GeneratedBed& bed) const {
    auto d = std::make_unique<DemSystem>(dem);
    ContactPairParams wall;
    wall.friction = 0.3;
    wall.restitution = 0.3;
    d->addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(gen.box_lo, gen.box_hi, 4), 0),
                  dem.particle_material, wall);
    for (const auto& s : bed.spheres) d->particles().add(s.position_m, s.radius_m, 2400);
    return d;
  }
};
}  // namespace

TEST(Consolidation, AGeneratedBedBecomesSteadyAndItsBinCarriesItsWeight) {
  const SmallBin bin;
  const GeneratedBed bed = generateHierarchicalBed(bin.gen);
  auto dem = bin.build(bed);
  double weight = 0;
  for (double m : dem->particles().mass) weight += 9.81 * m;
  ConsolidationConfig cc;
  int calls = 0;
  const ConsolidationResult r = consolidate(*dem, cc, [&](const EnergySample&) { ++calls; });
  EXPECT_TRUE(r.steady) << r.reason;
  EXPECT_GT(calls, 5);
  EXPECT_LT(r.time_s, cc.max_time_s);
  // The potential energy only falls (Fig. 9) and the bin carries the weight.
  EXPECT_LT(r.history.back().potential_j, r.history.front().potential_j);
  EXPECT_NEAR(dem->surface(0).force_n.z(), -weight, 0.01 * weight);
}

TEST(Consolidation, StopsAtTheMaximumTimeWhenNotSteady) {
  const SmallBin bin;
  auto dem = bin.build(generateRandomBed(bin.gen));  // a loose bed that has far to fall
  ConsolidationConfig cc;
  cc.max_time_s = 0.02;
  cc.min_time_s = 0.0;
  const ConsolidationResult r = consolidate(*dem, cc);
  EXPECT_FALSE(r.steady);
  EXPECT_NE(r.reason.find("not steady at max_time_s"), std::string::npos) << r.reason;
  EXPECT_NEAR(r.time_s, 0.02, 1e-9);
}

TEST(Consolidation, PackingWithoutFrictionFirstGivesADenserBedWithTheSandsOwnFrictionAfter) {
  const SmallBin bin;
  const GeneratedBed bed = generateHierarchicalBed(bin.gen);
  auto phi = [&](const DemSystem& d) {
    std::vector<Sphere> s;
    for (std::size_t i = 0; i < d.particles().size(); ++i)
      s.push_back({d.particles().position[i], d.particles().radius[i]});
    return slabPackingFraction(s, bin.gen.box_lo, bin.gen.box_hi, 0.0, 0.03);
  };
  auto plain = bin.build(bed), packed = bin.build(bed);
  ConsolidationConfig cc;
  consolidate(*plain, cc);
  cc.packing_friction = 0.0;
  std::vector<double> reported;  // the progress clock runs on through both stages
  const ConsolidationResult r =
      consolidate(*packed, cc, [&](const EnergySample& e) { reported.push_back(e.time_s); });
  ASSERT_FALSE(reported.empty());
  for (std::size_t k = 1; k < reported.size(); ++k) EXPECT_GT(reported[k], reported[k - 1]) << k;
  EXPECT_NEAR(reported.back(), r.time_s, 1e-9);
  EXPECT_NE(r.reason.find("packed with friction 0"), std::string::npos) << r.reason;
  // The second stage, which releases little of its own, is steady against what the whole released.
  EXPECT_TRUE(r.steady) << r.reason;
  EXPECT_GT(phi(*packed), phi(*plain) + 0.01) << phi(*packed) << " vs " << phi(*plain);
  EXPECT_EQ(packed->config().particle_contact.friction, 0.5);  // the sand's own friction is back
  double weight = 0;
  for (double m : packed->particles().mass) weight += 9.81 * m;
  EXPECT_NEAR(packed->surface(0).force_n.z(), -weight, 0.02 * weight);
}

TEST(BedFile, RoundTripsExactlyAndRefusesAnotherScene) {
  const SmallBin bin;
  auto dem = bin.build(generateHierarchicalBed(bin.gen));
  for (int s = 0; s < 200; ++s) dem->step();
  const BedDescription d =
      describeBed(bin.dem, bin.gen.box_lo, bin.gen.box_hi, {{"generation.method", "hierarchical"}});
  const std::string path = ::testing::TempDir() + "bed.fedembed";
  saveBed(path, *dem, d);
  const DemState s = loadBed(path, d);
  ASSERT_EQ(s.particles.size(), dem->particles().size());
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    EXPECT_EQ(s.particles.position[i], dem->particles().position[i]);
    EXPECT_EQ(s.particles.velocity[i], dem->particles().velocity[i]);
  }
  EXPECT_EQ(s.pair_shear, dem->state().pair_shear);
  EXPECT_EQ(bedHash(d).size(), 16u);
  // Another bin and another modulus: both named, with both values.
  DemConfig other = bin.dem;
  other.particle_material.youngs_modulus_pa = 2e7;
  const BedDescription d2 = describeBed(other, bin.gen.box_lo, Eigen::Vector3d(0.2, 0.08, 0.06),
                                        {{"generation.method", "hierarchical"}});
  EXPECT_NE(bedHash(d2), bedHash(d));
  try {
    loadBed(path, d2);
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("sand.youngs_modulus_pa: file 10000000, scene 20000000"), std::string::npos) << m;
    EXPECT_NE(
        m.find("bin.hi_m: file 0.10000000000000001 0.080000000000000002 0.059999999999999998, scene 0.2"),
        std::string::npos)
        << m;
  }
  // Corrupt and truncated files are refused.
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), {});
  std::string bad = data;
  bad[bad.size() / 2] ^= 0x11;
  std::ofstream(path, std::ios::binary) << bad;
  EXPECT_THROW(loadBed(path, d), Error);
  std::ofstream(path, std::ios::binary) << data.substr(0, 40);
  EXPECT_THROW(loadBed(path, d), Error);
}
