// Bed generation: no overlaps, inside the box, the requested radii, deterministic, and dense.
#include <gtest/gtest.h>

#include <algorithm>

#include "fedem_terramechanics/core/bed/bed_generation.h"

using namespace fedem_terramechanics::core;

namespace {
BedGenerationConfig smallBox() {
  BedGenerationConfig c;
  c.box_hi = Eigen::Vector3d(0.15, 0.1, 0.08);
  return c;
}

// Kolmogorov-Smirnov distance of the radii from uniform [a, b].
double ksUniform(std::vector<double> r, double a, double b) {
  std::sort(r.begin(), r.end());
  double d = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double f = (r[i] - a) / (b - a);
    d = std::max({d, std::abs(f - double(i) / r.size()), std::abs(f - double(i + 1) / r.size())});
  }
  return d;
}
}  // namespace

TEST(BedGeneration, EveryMethodGivesAValidBed) {
  const BedGenerationConfig c = smallBox();
  for (const GeneratedBed& b :
       {generateRandomBed(c), generateHanFengOwenBed(c), generateHierarchicalBed(c)}) {
    SCOPED_TRACE(b.method);
    ASSERT_GT(b.spheres.size(), 100u);
    EXPECT_LT(maxOverlapFraction(b.spheres, c.box_lo, c.box_hi), 1e-6);  // no overlaps, all inside the box
    std::vector<double> radii;
    for (const auto& s : b.spheres) radii.push_back(s.radius_m);
    // KS test at the 1 % level: D < 1.63 / sqrt(n). Compression does not change radii, but the
    // placement can favour small spheres near the end of a fill: the test would see it.
    EXPECT_LT(ksUniform(radii, c.radius_min_m, c.radius_max_m), 1.63 / std::sqrt(double(radii.size())));
  }
}

TEST(BedGeneration, CompressionMakesADenseBed) {
  const BedGenerationConfig c = smallBox();
  const GeneratedBed loose = generateRandomBed(c);
  const GeneratedBed han = generateHanFengOwenBed(c);
  const GeneratedBed hier = generateHierarchicalBed(c);
  EXPECT_LT(loose.packing_fraction, 0.3);
  // Drop and roll reaches about 0.5 in this small walled box (random loose packing is 0.55 in bulk);
  // stopping at the first contact stays far below: the rolling is what makes the bed.
  EXPECT_GT(han.packing_fraction, 0.45) << han.packing_fraction;
  EXPECT_GT(hier.packing_fraction, 0.45) << hier.packing_fraction;
  BedGenerationConfig sticky = c;
  sticky.rolling = false;
  EXPECT_LT(generateHanFengOwenBed(sticky).packing_fraction, han.packing_fraction - 0.1);
  EXPECT_GT(hier.bed_height_m, 0.5 * (c.box_hi.z() - c.box_lo.z()));
}

TEST(BedGeneration, TheSameSeedGivesTheSameBed) {
  BedGenerationConfig c = smallBox();
  const GeneratedBed a = generateHierarchicalBed(c), b = generateHierarchicalBed(c);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres[i].position_m, b.spheres[i].position_m);
    EXPECT_EQ(a.spheres[i].radius_m, b.spheres[i].radius_m);
  }
  c.seed = 2;
  EXPECT_NE(generateHierarchicalBed(c).spheres[0].position_m, a.spheres[0].position_m);
}

TEST(BedGeneration, StopsAtTheTargetCount) {
  BedGenerationConfig c = smallBox();
  c.target_count = 300;
  EXPECT_EQ(generateHanFengOwenBed(c).spheres.size(), 300u);
  EXPECT_EQ(generateHierarchicalBed(c).spheres.size(), 300u);
}

TEST(BedGeneration, BadConfigurationIsRefused) {
  BedGenerationConfig c = smallBox();
  c.radius_min_m = 0.008;  // above the maximum
  c.max_tilt_deg = 95;
  try {
    generateHanFengOwenBed(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(std::string(e.what()).find("bed.radius_min_m = 0.008"), std::string::npos);
  }
}

TEST(BedGeneration, SlabFractionOfOneSphereIsExact) {
  const std::vector<Sphere> s = {{Eigen::Vector3d(0.5, 0.5, 0.5), 0.1}};
  const double v = 4.0 / 3.0 * M_PI * 1e-3;
  EXPECT_NEAR(slabPackingFraction(s, {0, 0, 0}, {1, 1, 1}, 0, 1), v, 1e-15);
  EXPECT_NEAR(slabPackingFraction(s, {0, 0, 0}, {1, 1, 1}, 0, 0.5), 0.5 * v / 0.5, 1e-15);
}
