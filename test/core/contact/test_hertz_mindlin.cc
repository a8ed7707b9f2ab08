// Analytic checks of the contact law alone (two bodies integrated with the law in this file).
#include <gtest/gtest.h>

#include <cmath>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"

using namespace fedem_terramechanics::core;

namespace {
Material sand() { return Material{7.5e10, 0.3, 2400.0}; }

struct Impact {
  double peak_force = 0, max_overlap = 0, duration = 0, rebound_speed = 0;
};

// Two equal spheres head on at relative speed v0, integrated with velocity Verlet on the relative
// coordinate (reduced mass m*).
Impact headOn(const ContactLaw& law, double r, double m, double v0, double dt) {
  const double r_eff = r / 2, m_eff = m / 2;
  double gap = 0.0, v = -v0;  // gap < 0 is overlap; v is d(gap)/dt
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  Impact out;
  double t = 0;
  auto force = [&](double g, double vv) {
    if (g >= 0) return 0.0;
    const ContactForce f = evaluateHertzMindlin(law, r_eff, m_eff, -g, Eigen::Vector3d::UnitX(),
                                                Eigen::Vector3d(vv, 0, 0), shear, dt);
    return f.normal_force_n;
  };
  double f = force(gap, v);
  gap = -1e-15;
  do {
    v += 0.5 * dt * f / m_eff;
    gap += dt * v;
    f = force(gap, v);
    v += 0.5 * dt * f / m_eff;
    t += dt;
    out.peak_force = std::max(out.peak_force, f);
    out.max_overlap = std::max(out.max_overlap, -gap);
  } while (gap < 0 && t < 1.0);
  out.duration = t;
  out.rebound_speed = v;
  return out;
}
}  // namespace

TEST(HertzMindlin, HeadOnMatchesHertzTheory) {
  ContactPairParams p;
  p.restitution = 1.0;  // no damping: Hertz's elastic impact
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  const double r = 0.005, m = 2400.0 * 4.0 / 3.0 * M_PI * r * r * r, v0 = 0.5;
  const double r_eff = r / 2, m_eff = m / 2, e_star = law.e_star_pa;
  const double d_max = std::pow(15.0 * m_eff * v0 * v0 / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d_max, 1.5);
  const double t_c = 2.87 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v0), 0.2);
  const Impact imp = headOn(law, r, m, v0, t_c / 2000);
  EXPECT_NEAR(imp.max_overlap, d_max, 1e-3 * d_max);
  EXPECT_NEAR(imp.peak_force, f_max, 2e-3 * f_max);
  EXPECT_NEAR(imp.duration, t_c, 0.01 * t_c);  // 2.87 is Hertz's 2.868 rounded
  EXPECT_NEAR(imp.rebound_speed, v0, 1e-4 * v0);
}

TEST(HertzMindlin, RestitutionOverARange) {
  const double r = 0.006, m = 2400.0 * 4.0 / 3.0 * M_PI * r * r * r, v0 = 0.3;
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    ContactPairParams p;
    p.restitution = e;
    const ContactLaw law = ContactLaw::make(sand(), sand(), p);
    const Impact imp = headOn(law, r, m, v0, 1e-8);
    const double measured = imp.rebound_speed / v0;
    // The damping factor is calibrated for the clamped law (hertz_mindlin.h): e comes out as put in.
    EXPECT_NEAR(measured, e, 0.005) << "e = " << e;
  }
}

TEST(HertzMindlin, ElasticForceIsTheHertzLaw) {
  ContactPairParams p;
  p.restitution = 1.0;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  const double r_eff = 0.003, d = 1e-5;
  const ContactForce f = evaluateHertzMindlin(law, r_eff, 1e-3, d, Eigen::Vector3d::UnitZ(),
                                              Eigen::Vector3d::Zero(), shear, 1e-6);
  EXPECT_DOUBLE_EQ(f.normal_force_n, 4.0 / 3.0 * law.e_star_pa * std::sqrt(r_eff) * std::pow(d, 1.5));
  EXPECT_DOUBLE_EQ(f.force_on_j.z(), f.normal_force_n);
}

TEST(HertzMindlin, FrictionConeCapsTheTangentialForce) {
  ContactPairParams p;
  p.friction = 0.4;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  ContactForce f;
  for (int i = 0; i < 1000; ++i)
    f = evaluateHertzMindlin(law, 0.003, 1e-3, 1e-5, n, Eigen::Vector3d(0.2, 0.1, 0.0), shear, 1e-6);
  const Eigen::Vector3d ft = f.force_on_j - f.force_on_j.dot(n) * n;
  EXPECT_TRUE(f.sliding);
  EXPECT_NEAR(ft.norm(), 0.4 * f.normal_force_n, 1e-9 * f.normal_force_n);
  // It opposes the relative sliding of j on i.
  EXPECT_LT(ft.dot(Eigen::Vector3d(0.2, 0.1, 0.0)), 0.0);
}

TEST(HertzMindlin, StickingSpringIsMindlinStiffness) {
  ContactPairParams p;
  p.friction = 10.0;
  p.restitution = 1.0;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  const double r_eff = 0.003, d = 1e-5, dt = 1e-6;
  ContactForce f;
  for (int i = 0; i < 10; ++i)
    f = evaluateHertzMindlin(law, r_eff, 1e-3, d, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1e-3, 0, 0),
                             shear, dt);
  const double s_t = 8.0 * law.g_star_pa * std::sqrt(r_eff * d);
  EXPECT_FALSE(f.sliding);
  EXPECT_NEAR(f.force_on_j.x(), -s_t * 10 * 1e-3 * dt, 1e-12);
}

TEST(HertzMindlin, ShearSpringFollowsARotatingContactPlane) {
  ContactPairParams p;
  p.friction = 10.0;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  Eigen::Vector3d shear(1e-7, 0, 0);
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, 0, 1).normalized();
  evaluateHertzMindlin(law, 0.003, 1e-3, 1e-5, n, Eigen::Vector3d::Zero(), shear, 1e-6);
  EXPECT_NEAR(shear.dot(n), 0.0, 1e-20);
  EXPECT_NEAR(shear.norm(), 1e-7, 1e-15);
}

TEST(HertzMindlin, RateDampingIsMassProportional) {
  ContactPairParams p;
  p.damping_model = DampingModel::kMassProportionalRate;
  p.normal_damping_rate_per_s = 40.0;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  const double m = 0.01, v = -0.2, d = 1e-5, r = 0.003;
  const ContactForce f =
      evaluateHertzMindlin(law, r, m, d, Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, v), shear, 1e-6);
  EXPECT_NEAR(f.normal_force_n, 4.0 / 3.0 * law.e_star_pa * std::sqrt(r) * std::pow(d, 1.5) - 40.0 * m * v,
              1e-9);
}

TEST(HertzMindlin, NormalForceNeverPulls) {
  const ContactLaw law = ContactLaw::make(sand(), sand(), ContactPairParams{});
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();
  const ContactForce f = evaluateHertzMindlin(law, 0.003, 1e-3, 1e-9, Eigen::Vector3d::UnitZ(),
                                              Eigen::Vector3d(0, 0, 50.0), shear, 1e-6);
  EXPECT_EQ(f.normal_force_n, 0.0);
}

TEST(HertzMindlin, ValidationNamesPathValueAndRange) {
  ContactPairParams p;
  p.friction = -1.0;
  ValidationReport r;
  p.validate("contact.sand_sand", r);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_EQ(r.problems()[0], "contact.sand_sand.friction = -1 not in [0, 10]");
  Material m{1e9, 0.7, 1000};
  m.validate("sand", r);
  EXPECT_EQ(r.problems().back(), "sand.poisson_ratio = 0.7 not in [0, 0.5)");
}

TEST(HertzMindlin, RestitutionIsIndependentOfImpactSpeed) {
  ContactPairParams p;
  p.restitution = 0.5;
  const ContactLaw law = ContactLaw::make(sand(), sand(), p);
  const double r = 0.006, m = 2400.0 * 4.0 / 3.0 * M_PI * r * r * r;
  for (double v0 : {0.05, 0.5, 5.0}) {
    const Impact imp = headOn(law, r, m, v0, 2e-9 / std::pow(v0, 0.2));
    EXPECT_NEAR(imp.rebound_speed / v0, 0.5, 0.005) << "v0 = " << v0;
  }
}
