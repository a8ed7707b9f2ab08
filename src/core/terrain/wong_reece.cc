#include "fedem_terramechanics/core/terrain/wong_reece.h"

#include <cmath>
#include <sstream>

namespace fedem_terramechanics {
namespace core {

void WongReeceSoil::validate(const std::string& path, ValidationReport& r) const {
  r.require(n > 0.0 && n <= 3.0, path + ".n", n, "(0, 3]");
  r.require(k_c >= 0.0 && std::isfinite(k_c), path + ".k_c", k_c, "[0, inf) N/m^(n+1)");
  r.require(k_phi >= 0.0 && std::isfinite(k_phi), path + ".k_phi", k_phi, "[0, inf) N/m^(n+2)");
  r.require(k_c + k_phi > 0.0, path + ".k_phi", k_phi, "k_c + k_phi > 0 (a soil that carries a load)");
  r.require(cohesion_pa >= 0.0 && std::isfinite(cohesion_pa), path + ".cohesion_pa", cohesion_pa, "[0, inf)");
  r.require(friction_angle_deg >= 0.0 && friction_angle_deg < 90.0, path + ".friction_angle_deg",
            friction_angle_deg, "[0, 90)");
  r.require(shear_modulus_m > 0.0 && shear_modulus_m < 10.0, path + ".shear_modulus_m", shear_modulus_m,
            "(0, 10) m");
  r.require(c1 > 0.0 && c1 < 1.0, path + ".c1", c1, "(0, 1)");
  r.require(c2 >= 0.0 && c1 + c2 < 1.0, path + ".c2", c2, "[0, 1 - c1) (theta_m below theta_1 at s -> 1)");
  r.require(rear_ratio >= 0.0 && rear_ratio <= 1.0, path + ".rear_ratio", rear_ratio, "[0, 1]");
}

namespace {
struct Preset {
  const char* name;
  WongReeceSoil soil;
};
// Sources: Wong, Theory of Ground Vehicles (dry and LETE sand); Ishigami (the lunar simulant). K and c1/c2
// where the source gives none: K = 0.025 m and 0.43/0.32 (compact sand); LETE sand's K = 0.012 m is Chrono
// SCM's; the lunar simulant's c1/c2 are Ishigami's.
const Preset kPresets[] = {
    {"dry_sand", {1.1, 0.99e3, 1528.43e3, 1040.0, 28.0, 0.025, 0.43, 0.32, 0.0}},
    {"lete_sand", {0.79, 102e3, 5301e3, 1300.0, 31.1, 0.012, 0.43, 0.32, 0.0}},
    {"lunar_simulant", {1.0, 1.37e3, 8.14e5, 800.0, 37.2, 0.018, 0.40, 0.15, 0.0}},
};
}  // namespace

std::vector<std::string> wongReeceSoilPresetNames() {
  std::vector<std::string> v;
  for (const auto& p : kPresets) v.push_back(p.name);
  return v;
}

WongReeceSoil wongReeceSoilPreset(const std::string& name) {
  std::string names;
  for (const auto& p : kPresets) {
    if (name == p.name) return p.soil;
    names += (names.empty() ? "" : ", ") + std::string(p.name);
  }
  throw Error("soil '" + name + "' is not a Wong-Reece soil preset (valid: " + names + ", custom)");
}

WongReeceForces wongReeceForces(const WongReeceSoil& soil, double r, double b, double z, double s, bool shear,
                                int points) {
  if (!(r > 0.0 && b > 0.0)) throw Error("wong_reece: the wheel needs a positive radius and width");
  if (!(z >= 0.0 && z <= r))
    throw Error("wong_reece: sinkage " + std::to_string(z) + " m outside [0, r = " + std::to_string(r) +
                " m]: the rigid-wheel model does not hold there");
  if (shear && !(s >= 0.0 && s < 1.0))
    throw Error("wong_reece: slip " + std::to_string(s) + " outside [0, 1): this is the driven-wheel model");
  if (points < 8) points = 8;
  WongReeceForces f;
  if (z <= 0.0) return f;
  const double th1 = std::acos(1.0 - z / r);
  const double th2 = soil.rear_ratio > 0.0 ? -std::acos(1.0 - soil.rear_ratio * z / r) : 0.0;
  const double thm = (soil.c1 + soil.c2 * (shear ? s : 0.0)) * th1;
  f.entry_angle_rad = th1;
  f.exit_angle_rad = th2;
  f.max_stress_angle_rad = thm;
  const double k = (soil.k_c / b + soil.k_phi) * std::pow(r, soil.n);
  const double tan_phi = std::tan(soil.friction_angle_deg * M_PI / 180.0);
  auto sigma1 = [&](double th) {
    const double c = std::cos(th) - std::cos(th1);
    return c > 0.0 ? k * std::pow(c, soil.n) : 0.0;
  };
  // Composite Simpson over [theta_2, theta_1] (points rounded up to even).
  const int m = points + (points % 2);
  const double h = (th1 - th2) / m;
  double iw = 0.0, ig = 0.0, ir = 0.0, it = 0.0;
  for (int i = 0; i <= m; ++i) {
    const double th = th2 + i * h;
    const double sigma = th >= thm ? sigma1(th) : sigma1(th1 - (th - th2) / (thm - th2) * (th1 - thm));
    double tau = 0.0;
    if (shear) {
      const double j = r * ((th1 - th) - (1.0 - s) * (std::sin(th1) - std::sin(th)));
      tau = (soil.cohesion_pa + sigma * tan_phi) * (1.0 - std::exp(-j / soil.shear_modulus_m));
    }
    const double wgt = (i == 0 || i == m) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    iw += wgt * (sigma * std::cos(th) + tau * std::sin(th));
    ig += wgt * tau * std::cos(th);
    ir += wgt * sigma * std::sin(th);
    it += wgt * tau;
  }
  const double scale = h / 3.0;
  f.vertical_n = r * b * iw * scale;
  f.gross_traction_n = r * b * ig * scale;
  f.resistance_n = -r * b * ir * scale;
  f.drawbar_pull_n = f.gross_traction_n + f.resistance_n;
  f.torque_nm = r * r * b * it * scale;
  return f;
}

double wongReeceSinkage(const WongReeceSoil& soil, double r, double b, double load, double s, bool shear,
                        double max_fraction, int points) {
  if (!(load > 0.0)) return 0.0;
  double lo = 0.0, hi = std::min(1.0, max_fraction) * r;
  const double most = wongReeceForces(soil, r, b, hi, s, shear, points).vertical_n;
  if (!(most >= load)) {
    std::ostringstream m;
    m << "wong_reece: the soil cannot carry " << load << " N on this wheel at slip " << s << ": at sinkage "
      << hi << " m (" << max_fraction << " r) it carries " << most << " N";
    throw Error(m.str());
  }
  while (hi - lo > 1e-9 * r) {
    const double mid = 0.5 * (lo + hi);
    (wongReeceForces(soil, r, b, mid, s, shear, points).vertical_n < load ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double bekkerStaticSinkage(const WongReeceSoil& soil, double r, double b, double load) {
  const double n = soil.n;
  return std::pow(3.0 * load / ((3.0 - n) * (soil.k_c + b * soil.k_phi) * std::sqrt(2.0 * r)),
                  2.0 / (2.0 * n + 1.0));
}

}  // namespace core
}  // namespace fedem_terramechanics
