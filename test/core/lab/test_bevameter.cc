// The virtual bevameter: its fits recover the parameters of synthetic Bekker and Janosi-Hanamoto
// curves, refuse what cannot be fitted, and its plate and shear tests run on a small bed with the
// answers a sand must give (pressure rising with sinkage, shear strength rising with pressure).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation.h"
#include "fedem_terramechanics/core/lab/bevameter.h"

using namespace fedem_terramechanics::core;

TEST(Bevameter, TheBekkerFitRecoversTheParametersOfExactCurves) {
  const double n = 1.1, k_c = 990.0, k_phi = 1.528e6;
  std::vector<PlateTestResult> plates;
  int fitted = 0;
  for (double b : {0.05, 0.1, 0.2}) {
    PlateTestResult p;
    p.width_m = b;
    for (int k = 0; k <= 40; ++k) {
      const double z = 0.001 * k;
      p.curve.push_back({z, (k_c / b + k_phi) * std::pow(z, n)});
      fitted += z >= 0.002;
    }
    plates.push_back(p);
  }
  const BekkerFit f = fitBekker(plates, 0.002);
  EXPECT_NEAR(f.n, n, 1e-9);
  EXPECT_NEAR(f.k_c, k_c, 1e-6 * k_phi);  // k_c is small against k_phi / b here: compare on k_phi's scale
  EXPECT_NEAR(f.k_phi, k_phi, 1e-6 * k_phi);
  EXPECT_LT(f.rms_log_error, 1e-9);
  EXPECT_EQ(f.points, fitted);
}

TEST(Bevameter, TheBekkerFitHoldsKcAtZeroWhenTheWiderPlateIsStiffer) {
  const double n = 0.5;
  std::vector<PlateTestResult> plates;
  for (auto [b, k] : {std::pair{0.05, 4.0e6}, std::pair{0.1, 6.0e6}}) {  // stiffer when wider: k_c < 0
    PlateTestResult p;
    p.width_m = b;
    for (int i = 1; i <= 20; ++i) p.curve.push_back({0.001 * i, k * std::pow(0.001 * i, n)});
    plates.push_back(p);
  }
  const BekkerFit f = fitBekker(plates, 0.002);
  EXPECT_NEAR(f.n, n, 1e-9);
  EXPECT_EQ(f.k_c, 0.0);
  EXPECT_NEAR(f.k_c_unconstrained, -2.0e6 / (1.0 / 0.05 - 1.0 / 0.1), 1e-3);  // the line through both
  EXPECT_NEAR(f.k_phi, 5.0e6, 1e-3);                                          // the moduli's mean
}

TEST(Bevameter, TheBekkerFitNeedsTwoWidthsAndLoadedPoints) {
  PlateTestResult p;
  p.width_m = 0.1;
  for (double z = 0.001; z < 0.03; z += 0.001) p.curve.push_back({z, 1e5 * z});
  EXPECT_THROW(fitBekker({p}, 0.002), Error);
  PlateTestResult q = p;
  q.width_m = 0.05;
  q.curve = {{0.001, 10.0}, {0.002, 0.0}, {0.003, -5.0}};  // never loaded past 2 mm
  try {
    fitBekker({p, q}, 0.002);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("0.050 m plate has 0 loaded points"), std::string::npos) << e.what();
  }
}

TEST(Bevameter, TheShearFitRecoversCohesionFrictionAngleAndK) {
  const double c = 800.0, phi = 32.0, k = 0.012;
  std::vector<ShearTestResult> tests;
  for (double sigma : {10e3, 25e3, 50e3}) {
    ShearTestResult t;
    t.normal_pressure_pa = sigma;
    const double tau_max = c + sigma * std::tan(phi * M_PI / 180.0);
    for (double j = 0.0; j <= 0.06; j += 0.0005)
      t.curve.push_back({j, tau_max * (1.0 - std::exp(-j / k)), sigma});
    tests.push_back(t);
  }
  const ShearFit f = fitJanosiHanamoto(tests);
  EXPECT_NEAR(f.friction_angle_deg, phi, 1e-6);
  EXPECT_NEAR(f.cohesion_pa, c, 1e-3);
  EXPECT_NEAR(f.shear_modulus_m, k, 1e-6 * k);
  EXPECT_LT(f.rms_error_pa, 1e-6);
  EXPECT_THROW(fitJanosiHanamoto({tests[0]}), Error);
  std::vector<ShearTestResult> same = {tests[0], tests[0]};
  EXPECT_THROW(fitJanosiHanamoto(same), Error);
}

namespace {
const Eigen::Vector3d kBinLo(0.0, 0.0, 0.0), kBinHi(0.3, 0.2, 0.08);

// The package's sand in a 0.3 x 0.2 x 0.08 m bin, empty.
std::unique_ptr<DemSystem> sandBin() {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2400};
  c.particle_contact.friction = 0.8;
  c.particle_contact.restitution = 0.3;
  c.particle_contact.rolling_friction = 0.8;
  c.particle_contact.rolling_model = RollingModel::kElasticPlastic;
  c.time_step_s = 1.6e-5;
  c.impact_speed_m_s = 0.8;
  c.domain_lo = kBinLo - Eigen::Vector3d::Constant(0.05);
  c.domain_hi = kBinHi + Eigen::Vector3d::Constant(0.1);
  c.guards.max_overlap_fraction = 0.35;
  auto dem = std::make_unique<DemSystem>(c);
  ContactPairParams wall;
  wall.friction = 0.3;
  wall.restitution = 0.3;
  dem->addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(kBinLo, kBinHi, 8), 0),
                  Material{7.5e10, 0.3, 2400}, wall);
  return dem;
}

// That bin filled (hierarchical generation) and consolidated.
std::unique_ptr<DemSystem> smallBed() {
  BedGenerationConfig gen;
  gen.box_lo = kBinLo;
  gen.box_hi = kBinHi;
  const GeneratedBed bed = generateBed("hierarchical", gen);
  auto dem = sandBin();
  for (const auto& s : bed.spheres) dem->particles().add(s.position_m, s.radius_m, 2400);
  ConsolidationConfig cons;
  cons.max_time_s = 0.4;
  cons.packing_friction = 0.0;
  consolidate(*dem, cons, {});
  return dem;
}
}  // namespace

TEST(Bevameter, PlateAndShearTestsOnABedGiveASandsAnswers) {
  auto bed = smallBed();
  const DemState settled = bed->state();
  BevameterSite site;
  site.x_m = 0.15;
  site.y_m = 0.1;
  site.region_half_m = 0.15;
  PlateTestConfig plate;
  plate.width_m = 0.06;
  plate.length_m = 0.12;
  plate.speed_m_s = 0.05;
  plate.max_sinkage_m = 0.012;
  plate.max_pressure_pa = 6e4;
  const PlateTestResult p = runPlateTest(*bed, site, plate);
  ASSERT_GT(p.curve.size(), 20u);
  EXPECT_LT(p.curve.back().pressure_pa, 6e4 * 1.5);  // it stopped at the load limit (or the sinkage)
  // Pressure rises with sinkage: the mean over the last quarter is above that of the second.
  const std::size_t q = p.curve.size() / 4;
  double second = 0.0, last = 0.0;
  for (std::size_t i = q; i < 2 * q; ++i) second += p.curve[i].pressure_pa / q;
  for (std::size_t i = p.curve.size() - q; i < p.curve.size(); ++i) last += p.curve[i].pressure_pa / q;
  EXPECT_GT(last, 2.0 * second) << second << " -> " << last << " Pa";
  EXPECT_GT(last, 1e3);

  // Both rings: the square one dragged along x, the annular one turned about its axis.
  for (ShearRing ring : {ShearRing::kSquare, ShearRing::kAnnular}) {
    SCOPED_TRACE(shearRingName(ring));
    std::vector<double> peaks;
    for (double sigma : {3e3, 9e3}) {
      auto dem = sandBin();
      dem->setState(settled);
      ShearTestConfig shear;
      shear.ring = ring;
      shear.side_m = 0.08;
      shear.inner_radius_m = 0.025;
      shear.outer_radius_m = 0.055;
      shear.grousers = 8;
      shear.wall_depth_m = 0.015;
      shear.normal_pressure_pa = sigma;
      shear.settle_s = 0.05;
      shear.shear_distance_m = 0.02;
      shear.shear_speed_m_s = 0.1;
      const ShearTestResult s = runShearTest(*dem, site, shear);
      ASSERT_GT(s.curve.size(), 20u);
      EXPECT_NEAR(s.curve.back().displacement_m, 0.02, 0.002);
      double peak = 0.0, held = 0.0;
      for (const auto& pt : s.curve) {
        peak = std::max(peak, pt.shear_stress_pa);
        held += pt.normal_stress_pa / s.curve.size();
      }
      EXPECT_NEAR(held, sigma, 0.3 * sigma);  // the dead weight holds the pressure while the ring moves
      std::printf("%s ring, sigma %.0f Pa: peak tau %.0f Pa, held %.0f Pa\n", shearRingName(ring), sigma,
                  peak, held);
      peaks.push_back(peak);
    }
    // Mohr-Coulomb: stronger under more pressure (square ring: 7.4 and 11.1 kPa measured; its leading
    // wall pushes sand too, which adds a part that does not grow with the pressure).
    EXPECT_GT(peaks[1], 1.2 * peaks[0]);
    EXPECT_GT(peaks[0], 0.3 * 3e3);  // and with a friction angle well above zero
  }
}

TEST(Bevameter, BadTestSettingsAreRefusedWithTheirNames) {
  auto dem = std::make_unique<DemSystem>(DemConfig{});
  PlateTestConfig plate;
  plate.length_m = 0.01;  // shorter than its width
  try {
    runPlateTest(*dem, BevameterSite{}, plate);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("plate.length_m"), std::string::npos) << e.what();
  }
  ShearTestConfig shear;
  shear.normal_pressure_pa = -1.0;
  EXPECT_THROW(runShearTest(*dem, BevameterSite{}, shear), ConfigError);
}
