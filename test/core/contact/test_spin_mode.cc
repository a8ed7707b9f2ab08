// The force-chain spin mode (core/contact/spin_mode.h): the predicted step limit against the engine's own
// grain in an FCC dozen, and the set-up check that refuses a step above it.
#include <gtest/gtest.h>

#include "fedem_terramechanics/core/contact/rolling_resistance.h"
#include "fedem_terramechanics/core/contact/spin_mode.h"
#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/error.h"

using namespace fedem_terramechanics::core;

namespace {
// A grain pressed by twelve held neighbours (a close-packed cluster at `overlap` of a radius, as in a
// force chain under the wheel), given a small spin: the largest spin it reaches in 400 steps over the
// spin it was given.
double spinGrowthInACluster(double overlap, double dt, RollingModel model, double mu_r) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2600.0};
  c.particle_contact.friction = 0.8;
  c.particle_contact.restitution = 0.3;
  c.particle_contact.rolling_friction = mu_r;
  c.particle_contact.rolling_model = model;
  c.gravity_m_s2.setZero();
  c.time_step_s = dt;
  c.allow_unstable_time_step = true;  // the steps measured here are past the spin limit on purpose
  c.guards.max_overlap_fraction = 0.5;
  c.guards.max_energy_gain_fraction = 1e9;  // let the spin grow: that is what is measured
  DemSystem dem(c);
  const double r = 0.006, d = 2.0 * r - overlap * r;
  dem.particles().add(Eigen::Vector3d::Zero(), r, 2600.0);
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int e = -1; e <= 1; ++e) {
        const Eigen::Vector3d v(a, b, e);
        if (v.squaredNorm() == 2.0) dem.particles().add(v.normalized() * d, r, 2600.0);  // the FCC dozen
      }
  dem.setActiveRegion(
      Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-0.001), Eigen::Vector3d::Constant(0.001)));
  dem.particles().angular_velocity[0] = Eigen::Vector3d(0.3, -0.2, 0.1);
  const double given = dem.particles().angular_velocity[0].norm();
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    dem.step();
    for (std::size_t i = 0; i < dem.particles().size(); ++i)
      if (dem.particles().id[i] == 0) worst = std::max(worst, dem.particles().angular_velocity[i].norm());
  }
  return worst / given;
}
}  // namespace

TEST(RollingResistance, AGrainInAForceChainKeepsItsSpinDownAtTheSceneStep) {
  // The sand scenes' step (1.6e-5 s) with their sand (E = 1e8, friction 0.8, rolling spring 0.8):
  // from 10 to 40 % overlap the spin only decays (to 0.16-0.24 of what it was given, measured).
  for (double overlap : {0.1, 0.2, 0.25, 0.3, 0.4})
    EXPECT_LE(spinGrowthInACluster(overlap, 1.6e-5, RollingModel::kElasticPlastic, 0.8), 1.0) << overlap;
  // The constant torque of the same size does not settle at this step: its spin grows 1400-2500
  // times at 20-30 % overlap (measured), one more reason the sand uses the spring.
  EXPECT_GT(spinGrowthInACluster(0.25, 1.6e-5, RollingModel::kConstantTorque, 0.8), 10.0);
}

TEST(RollingResistance, AtTwentyMicrosecondsTheSpinOfAGrainInAForceChainGrows) {
  // Where the step fails: at 2e-5 s (15 % of the Rayleigh time, inside the time-step check, which
  // looks at free impacts) the spin mode of such a grain is unstable with rolling resistance of
  // either model, and at 25 % overlap with sliding friction alone. This is the limit that set the
  // scenes' step; a guard (speed, domain, energy) stops a run that crosses it.
  // Measured (growth of the spin over 400 steps): at 10-40 % overlap 440-5500 times with either
  // rolling model; with sliding friction alone 2600 times at 25 % (decaying at the others).
  for (double overlap : {0.1, 0.2, 0.4}) {
    EXPECT_GT(spinGrowthInACluster(overlap, 2e-5, RollingModel::kConstantTorque, 0.8), 10.0) << overlap;
    EXPECT_GT(spinGrowthInACluster(overlap, 2e-5, RollingModel::kElasticPlastic, 0.8), 10.0) << overlap;
  }
  EXPECT_GT(spinGrowthInACluster(0.25, 2e-5, RollingModel::kConstantTorque, 0.0), 10.0);
}

namespace {
ContactLaw sandLaw(double mu_r, RollingModel model) {
  ContactPairParams p;
  p.friction = 0.8;
  p.restitution = 0.3;
  p.rolling_friction = mu_r;
  p.rolling_model = model;
  const Material sand{1e8, 0.3, 2600.0};
  return ContactLaw::make(sand, sand, p);
}
}  // namespace

TEST(SpinMode, PredictsTheMeasuredStepsOfTheForceChainGrain) {
  const ContactLaw spring = sandLaw(0.8, RollingModel::kElasticPlastic),
                   sliding = sandLaw(0.0, RollingModel::kConstantTorque);
  for (double overlap : {0.1, 0.2, 0.25, 0.3, 0.4}) {
    const double limit = forceChainSpinStep(spring, 0.006, 2600.0, overlap);
    EXPECT_GT(limit, 1.6e-5) << overlap;  // decays there (measured above)
    EXPECT_LT(limit, 2.0e-5) << overlap;  // grows there
  }
  // Sliding friction alone: unstable at 2e-5 at 25 % overlap only (measured above).
  EXPECT_LT(forceChainSpinStep(sliding, 0.006, 2600.0, 0.25), 2.0e-5);
  EXPECT_GT(forceChainSpinStep(sliding, 0.006, 2600.0, 0.1), 2.0e-5);
  EXPECT_GT(forceChainSpinStep(sliding, 0.006, 2600.0, 0.4), 2.0e-5);
}

TEST(SpinMode, TheEngineIsStableJustBelowThePredictedStepAndNotAbove) {
  // Measured: at 0.99 of the predicted step the spin decays to 0.19-0.25 of what it was given, at
  // 1.03 it grows 1000-3900 times, with the rolling spring and with sliding friction alone.
  const ContactLaw spring = sandLaw(0.8, RollingModel::kElasticPlastic),
                   sliding = sandLaw(0.0, RollingModel::kConstantTorque);
  for (double overlap : {0.15, 0.35}) {
    const double with_spring = forceChainSpinStep(spring, 0.006, 2600.0, overlap);
    const double alone = forceChainSpinStep(sliding, 0.006, 2600.0, overlap);
    EXPECT_LT(spinGrowthInACluster(overlap, 0.97 * with_spring, RollingModel::kElasticPlastic, 0.8), 1.0);
    EXPECT_GT(spinGrowthInACluster(overlap, 1.05 * with_spring, RollingModel::kElasticPlastic, 0.8), 10.0);
    EXPECT_LT(spinGrowthInACluster(overlap, 0.97 * alone, RollingModel::kConstantTorque, 0.0), 1.0);
    EXPECT_GT(spinGrowthInACluster(overlap, 1.05 * alone, RollingModel::kConstantTorque, 0.0), 10.0);
  }
}

TEST(SpinMode, TheLimitGrowsWithTheRadiusAsCoarseGrainingNeeds) {
  // K ~ E R^3 and I ~ rho R^5 with a damping ratio independent of R: the step scales with R.
  const ContactLaw spring = sandLaw(0.8, RollingModel::kElasticPlastic);
  EXPECT_NEAR(forceChainSpinStepUpTo(spring, 0.012, 2600.0, 0.35) /
                  forceChainSpinStepUpTo(spring, 0.006, 2600.0, 0.35),
              2.0, 1e-6);
}

TEST(SpinMode, TheSetUpReportsTheSpinLimitAndWarnsAboveItWithoutRefusing) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2600.0};
  c.particle_contact.friction = 0.8;
  c.particle_contact.restitution = 0.3;
  c.particle_contact.rolling_friction = 0.8;
  c.particle_contact.rolling_model = RollingModel::kElasticPlastic;
  c.guards.max_overlap_fraction = 0.35;
  c.time_step_s = 2e-5;  // 15 % of the Rayleigh time and far below the Hertz time: only the spin limit
  {
    DemSystem dem(c);
    dem.particles().add(Eigen::Vector3d::Zero(), 0.006, 2600.0);
    const DemTimeScales t = dem.timeScales();
    EXPECT_NEAR(t.spin_mode_s, forceChainSpinStepUpTo(dem.particleLaw(), 0.006, 2600.0, 0.35), 1e-12);
    EXPECT_LT(t.spin_mode_s, c.time_step_s);
    EXPECT_GT(t.max_time_step_s, c.time_step_s);  // the enforced limits allow it
    const std::vector<std::string> w = dem.setUpWarnings();
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("above the force-chain spin limit"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find("12 like spheres at up to 35 % overlap"), std::string::npos) << w[0];
    EXPECT_NO_THROW(dem.step());
  }
  c.time_step_s = 1.6e-5;  // below it at this radius and density
  DemSystem dem(c);
  dem.particles().add(Eigen::Vector3d::Zero(), 0.006, 2600.0);
  EXPECT_TRUE(dem.setUpWarnings().empty());
}
