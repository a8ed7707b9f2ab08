#include "fedem_terramechanics/core/contact/material.h"

#include <cmath>

#include "fedem_terramechanics/core/contact/contact_params.h"
#include "fedem_terramechanics/core/contact/hertz_mindlin.h"

namespace fedem_terramechanics {
namespace core {

void Material::validate(const std::string& path, ValidationReport& r) const {
  r.require(std::isfinite(youngs_modulus_pa) && youngs_modulus_pa > 0.0 && youngs_modulus_pa <= 1e13,
            path + ".youngs_modulus_pa", youngs_modulus_pa, "(0, 1e13]");
  r.require(std::isfinite(poisson_ratio) && poisson_ratio >= 0.0 && poisson_ratio < 0.5,
            path + ".poisson_ratio", poisson_ratio, "[0, 0.5)");
  r.require(std::isfinite(density_kg_m3) && density_kg_m3 > 0.0 && density_kg_m3 <= 1e5,
            path + ".density_kg_m3", density_kg_m3, "(0, 1e5]");
}

double effectiveYoungsModulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa +
                (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus_pa);
}

double effectiveShearModulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson_ratio) * (1.0 + a.poisson_ratio) / a.youngs_modulus_pa +
                2.0 * (2.0 - b.poisson_ratio) * (1.0 + b.poisson_ratio) / b.youngs_modulus_pa);
}

DampingModel dampingModelFromName(const std::string& name) {
  if (name == "restitution") return DampingModel::kRestitution;
  if (name == "rate") return DampingModel::kMassProportionalRate;
  throw Error("unknown damping model '" + name + "' (valid: restitution, rate)");
}

const char* dampingModelName(DampingModel model) {
  return model == DampingModel::kRestitution ? "restitution" : "rate";
}

RollingModel rollingModelFromName(const std::string& name) {
  if (name == "constant_torque") return RollingModel::kConstantTorque;
  if (name == "elastic_plastic") return RollingModel::kElasticPlastic;
  throw Error("unknown rolling model '" + name + "' (valid: constant_torque, elastic_plastic)");
}

const char* rollingModelName(RollingModel model) {
  return model == RollingModel::kConstantTorque ? "constant_torque" : "elastic_plastic";
}

void ContactPairParams::validate(const std::string& path, ValidationReport& r) const {
  r.require(std::isfinite(friction) && friction >= 0.0 && friction <= 10.0, path + ".friction", friction,
            "[0, 10]");
  r.require(std::isfinite(rolling_friction) && rolling_friction >= 0.0 && rolling_friction <= 1.0,
            path + ".rolling_friction", rolling_friction, "[0, 1]");
  r.require(
      std::isfinite(rolling_damping_ratio) && rolling_damping_ratio >= 0.0 && rolling_damping_ratio <= 1.0,
      path + ".rolling_damping_ratio", rolling_damping_ratio, "[0, 1]");
  if (damping_model == DampingModel::kRestitution) {
    r.require(std::isfinite(restitution) && restitution > 0.0 && restitution <= 1.0, path + ".restitution",
              restitution, "(0, 1]");
  } else {
    r.require(std::isfinite(normal_damping_rate_per_s) && normal_damping_rate_per_s >= 0.0 &&
                  normal_damping_rate_per_s <= 1e6,
              path + ".normal_damping_rate_per_s", normal_damping_rate_per_s, "[0, 1e6]");
    r.require(std::isfinite(tangential_damping_rate_per_s) && tangential_damping_rate_per_s >= 0.0 &&
                  tangential_damping_rate_per_s <= 1e6,
              path + ".tangential_damping_rate_per_s", tangential_damping_rate_per_s, "[0, 1e6]");
  }
}

double clampedHertzRestitution(double f) {
  // Dimensionless impact: x'' = -(x^1.5 + c x^0.25 x'), force clamped at >= 0, x(0) = 0, x'(0) = 1,
  // with c = f sqrt(3/2) (S_n = 2 E* sqrt(R d) against k_n = (4/3) E* sqrt(R d)).
  const double c = f * std::sqrt(1.5), dt = 1e-3;
  auto acc = [c](double x, double v) {
    return x <= 0.0 ? 0.0 : -std::max(0.0, std::pow(x, 1.5) + c * std::pow(x, 0.25) * v);
  };
  double x = 0.0, v = 1.0, a = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    v += 0.5 * dt * a;
    x += dt * v;
    a = acc(x, v);
    v += 0.5 * dt * a;
    if (x <= 0.0) break;
  }
  return std::max(0.0, -v);
}

double restitutionDampingFactor(double e) {
  if (e >= 1.0) return 0.0;
  // e falls monotonically with f; start from the unclamped LIGGGHTS value and bracket.
  double lo = 0.0, hi = std::max(1e-3, -2.0 * std::sqrt(5.0 / 6.0) * restitutionBeta(e));
  while (clampedHertzRestitution(hi) > e && hi < 1e3) hi *= 2.0;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clampedHertzRestitution(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ContactLaw ContactLaw::make(const Material& a, const Material& b, const ContactPairParams& p) {
  ContactLaw law;
  law.e_star_pa = effectiveYoungsModulus(a, b);
  law.g_star_pa = effectiveShearModulus(a, b);
  law.friction = p.friction;
  law.rolling_friction = p.rolling_friction;
  law.rolling_model = p.rolling_model;
  law.rolling_damping_ratio = p.rolling_damping_ratio;
  law.damping_model = p.damping_model;
  law.damping_factor = restitutionDampingFactor(p.restitution);
  law.tangential_damping_ratio = std::sqrt(4.0 * law.g_star_pa / law.e_star_pa);
  law.normal_rate_per_s = p.normal_damping_rate_per_s;
  law.tangential_rate_per_s = p.tangential_damping_rate_per_s;
  if (law.damping_model == DampingModel::kRestitution) {
    law.root_damping_n = law.damping_factor;
    law.root_damping_t = law.damping_factor * law.tangential_damping_ratio;
  } else {
    law.mass_damping_n = law.normal_rate_per_s;
    law.mass_damping_t = law.tangential_rate_per_s;
  }
  return law;
}

}  // namespace core
}  // namespace fedem_terramechanics
