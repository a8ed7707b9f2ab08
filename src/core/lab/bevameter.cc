#include "fedem_terramechanics/core/lab/bevameter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "fedem_terramechanics/core/terrain/dem_terrain.h"

namespace fedem_terramechanics {
namespace core {
namespace {

// Highest grain top whose sphere reaches into the rectangle (from above) [m]; -inf for none.
double highestTopOver(const Particles& p, double x0, double x1, double y0, double y1) {
  double top = -INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d& c = p.position[i];
    const double r = p.radius[i];
    if (c.x() + r < x0 || c.x() - r > x1 || c.y() + r < y0 || c.y() - r > y1) continue;
    top = std::max(top, c.z() + r);
  }
  return top;
}

void freezeAllBut(DemSystem& dem, const BevameterSite& s) {
  const double h = s.region_half_m;
  dem.setActiveRegion(Eigen::AlignedBox3d(Eigen::Vector3d(s.x_m - h, s.y_m - h, -INFINITY),
                                          Eigen::Vector3d(s.x_m + h, s.y_m + h, INFINITY)));
}

void setPose(MeshSurface& m, const Eigen::Vector3d& at, const Eigen::Matrix3d& rotation,
             const Eigen::Vector3d& v, const Eigen::Vector3d& w = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(at);
  pose.rotate(rotation);
  m.setMotion(pose, v, w);
}

// Mean of a running sum over a sample.
struct Sample {
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), torque = Eigen::Vector3d::Zero();
  double position = 0.0;
  int steps = 0;
  void add(const Eigen::Vector3d& f, double x, const Eigen::Vector3d& m = Eigen::Vector3d::Zero()) {
    force += f;
    torque += m;
    position += x;
    ++steps;
  }
  void clear() { *this = Sample(); }
};

}  // namespace

void PlateTestConfig::validate(const std::string& path, ValidationReport& r) const {
  r.require(width_m > 0.0 && width_m < 10.0, path + ".width_m", width_m, "(0, 10) m");
  r.require(length_m >= width_m && length_m < 10.0, path + ".length_m", length_m, "[width_m, 10) m");
  r.require(speed_m_s > 0.0 && speed_m_s <= 1.0, path + ".speed_m_s", speed_m_s, "(0, 1] m/s");
  r.require(max_sinkage_m > 0.0 && max_sinkage_m < 1.0, path + ".max_sinkage_m", max_sinkage_m, "(0, 1) m");
  r.require(max_pressure_pa > 0.0 && max_pressure_pa <= 1e8, path + ".max_pressure_pa", max_pressure_pa,
            "(0, 1e8] Pa");
  r.require(sample_s > 0.0 && sample_s < 1.0, path + ".sample_s", sample_s, "(0, 1) s");
}

ShearRing shearRingFromName(const std::string& name, const std::string& what) {
  if (name == "annular") return ShearRing::kAnnular;
  if (name == "square") return ShearRing::kSquare;
  throw ConfigError({what + ": '" + name + "' is not a shear ring (annular or square)"});
}

const char* shearRingName(ShearRing ring) { return ring == ShearRing::kAnnular ? "annular" : "square"; }

double ShearTestConfig::area() const {
  return ring == ShearRing::kSquare
             ? side_m * side_m
             : M_PI * (outer_radius_m * outer_radius_m - inner_radius_m * inner_radius_m);
}

void ShearTestConfig::validate(const std::string& path, ValidationReport& r) const {
  if (ring == ShearRing::kSquare) {
    r.require(side_m > 0.0 && side_m < 10.0, path + ".side_m", side_m, "(0, 10) m");
    r.require(wall_depth_m > 0.0 && wall_depth_m < side_m, path + ".wall_depth_m", wall_depth_m,
              "(0, side_m)");
  } else {
    r.require(inner_radius_m > 0.0 && inner_radius_m < 5.0, path + ".inner_radius_m", inner_radius_m,
              "(0, 5) m");
    r.require(outer_radius_m > inner_radius_m && outer_radius_m < 5.0, path + ".outer_radius_m",
              outer_radius_m, "(inner_radius_m, 5) m");
    r.require(grousers >= 2 && grousers <= 360, path + ".grousers", grousers, "[2, 360]");
    r.require(wall_depth_m > 0.0 && wall_depth_m < outer_radius_m, path + ".wall_depth_m", wall_depth_m,
              "(0, outer_radius_m)");
  }
  r.require(normal_pressure_pa > 0.0 && normal_pressure_pa <= 1e7, path + ".normal_pressure_pa",
            normal_pressure_pa, "(0, 1e7] Pa");
  r.require(load_ramp_s > 0.0 && load_ramp_s <= 10.0, path + ".load_ramp_s", load_ramp_s, "(0, 10] s");
  r.require(settle_s >= 0.0 && settle_s <= 10.0, path + ".settle_s", settle_s, "[0, 10] s");
  r.require(shear_speed_m_s > 0.0 && shear_speed_m_s <= 1.0, path + ".shear_speed_m_s", shear_speed_m_s,
            "(0, 1] m/s");
  r.require(shear_distance_m > 0.0 && shear_distance_m < 1.0, path + ".shear_distance_m", shear_distance_m,
            "(0, 1) m");
  r.require(sample_s > 0.0 && sample_s < 1.0, path + ".sample_s", sample_s, "(0, 1) s");
}

PlateTestResult runPlateTest(DemSystem& dem, const BevameterSite& site, const PlateTestConfig& c,
                             const BevameterProgress& progress) {
  ValidationReport report;
  c.validate("plate", report);
  report.throwIfAny();
  const double hl = 0.5 * c.length_m, hb = 0.5 * c.width_m;
  const double x0 = site.x_m - hl, x1 = site.x_m + hl, y0 = site.y_m - hb, y1 = site.y_m + hb;
  PlateTestResult out;
  out.width_m = c.width_m;
  out.length_m = c.length_m;
  out.surface_z_m =
      meanColumnTop(dem.particles(), Eigen::Vector3d(x0, y0, 0.0), Eigen::Vector3d(x1, y1, 0.0));
  const double top = highestTopOver(dem.particles(), x0, x1, y0, y1);
  if (!std::isfinite(out.surface_z_m) || !std::isfinite(top))
    throw Error("plate test: no sand under the plate at (" + std::to_string(site.x_m) + ", " +
                std::to_string(site.y_m) + ")");
  // The plate's length along x, its width along y; about 1 cm cells.
  const int nx = std::max(2, int(std::ceil(c.length_m / 0.01))),
            ny = std::max(2, int(std::ceil(c.width_m / 0.01)));
  auto plate = std::make_shared<MeshSurface>("plate", makeRectangleMesh(-hl, hl, -hb, hb, 0.0, nx, ny), 5);
  const int si = dem.addSurface(plate, site.material, site.contact);
  freezeAllBut(dem, site);
  const double dt = dem.config().time_step_s, area = c.width_m * c.length_m;
  const int per_sample = std::max(1, int(std::lround(c.sample_s / dt)));
  double z = top + 1e-3;
  const Eigen::Vector3d v(0.0, 0.0, -c.speed_m_s);
  Sample s;
  int reported = 0;
  while (out.surface_z_m - z < c.max_sinkage_m &&
         (out.curve.empty() || out.curve.back().pressure_pa < c.max_pressure_pa)) {
    setPose(*plate, Eigen::Vector3d(site.x_m, site.y_m, z), Eigen::Matrix3d::Identity(), v);
    dem.step();
    s.add(dem.surface(si).force_n, out.surface_z_m - z);
    z -= c.speed_m_s * dt;
    if (s.steps == per_sample) {
      out.curve.push_back({s.position / s.steps, s.force.z() / s.steps / area});
      s.clear();
      const int tenth = int(10.0 * (out.surface_z_m - z) / c.max_sinkage_m);
      if (progress && tenth > reported && tenth > 0) {
        reported = tenth;
        char line[160];
        std::snprintf(line, sizeof line, "plate %.3f m: sinkage %.1f mm, pressure %.1f kPa", c.width_m,
                      1e3 * out.curve.back().sinkage_m, 1e-3 * out.curve.back().pressure_pa);
        progress(line);
      }
    }
  }
  if (progress && !out.curve.empty()) {
    char line[200];
    const bool load = out.curve.back().pressure_pa >= c.max_pressure_pa;
    std::snprintf(line, sizeof line, "plate %.3f m: done at sinkage %.1f mm, pressure %.1f kPa (%s)",
                  c.width_m, 1e3 * out.curve.back().sinkage_m, 1e-3 * out.curve.back().pressure_pa,
                  load ? "the load limit, max_pressure_pa" : "the sinkage limit");
    progress(line);
  }
  return out;
}

namespace {

// One shear test: the ring, where it is and how it moves, and the test's phases.
class ShearRun {
 public:
  ShearRun(DemSystem& dem, const BevameterSite& site, const ShearTestConfig& c)
      : dem_(dem), c_(c), annular_(c.ring == ShearRing::kAnnular) {
    // The footprint over which the sand's surface is read.
    ha_ = annular_ ? c.outer_radius_m : 0.5 * c.side_m;
    surface_ = meanColumnTop(dem.particles(), Eigen::Vector3d(site.x_m - ha_, site.y_m - ha_, 0.0),
                             Eigen::Vector3d(site.x_m + ha_, site.y_m + ha_, 0.0));
    if (!std::isfinite(surface_)) throw Error("shear test: no sand under the ring");
    makeRing();
    si_ = dem.addSurface(ring_, site.material, site.contact);
    freezeAllBut(dem, site);
    dt_ = dem.config().time_step_s;
    area_ = c.area();
    target_ = c.normal_pressure_pa * area_;
    r_mean_ = 0.5 * (c.inner_radius_m + c.outer_radius_m);
    // tau from the torque of a uniform shear stress over the annulus.
    torque_per_pa_ = 2.0 * M_PI / 3.0 * (std::pow(c.outer_radius_m, 3) - std::pow(c.inner_radius_m, 3));
    at_ = Eigen::Vector3d(site.x_m, site.y_m, surface_);
    mass_ = target_ / 9.81;
  }

  // Set the ring in as an experimenter pushes a shear ring's grousers into the sand: its lid at the
  // sand's mean surface, the grains its lid and its walls or grousers cut through removed (a wall is a
  // sheet of no thickness: one layer of grains along each), and those above its lid. Pressed in from
  // above instead, the grousers stand on the dense bed's top grains: at 3 times the normal load the lid
  // was still 20 mm above the surface with 20 mm grousers (measured on both shipped beds).
  std::size_t setIn() {
    const Particles& p = dem_.particles();
    std::vector<std::uint8_t> drop(p.size(), 0);
    std::vector<SurfaceHit> hits;
    setPose(*ring_, at_, base_, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d d = p.position[i] - at_;
      const double r = p.radius[i], rho = std::hypot(d.x(), d.y());
      const bool under = annular_ ? rho + r >= c_.inner_radius_m && rho - r <= c_.outer_radius_m
                                  : std::abs(d.x()) - r <= ha_ && std::abs(d.y()) - r <= ha_;
      if (!under || d.z() < -c_.wall_depth_m - r) continue;
      if (d.z() > 0.0) {
        drop[i] = 1;
        continue;
      }
      hits.clear();
      ring_->findContacts(p.position[i], r, hits);
      drop[i] = !hits.empty();
    }
    return dem_.removeParticles(drop);
  }

  // The load, ramped in over load_ramp_s, and settle_s under it. A ring whose lid sinks past its walls'
  // depth below the surface is not carried: the test stops and says so.
  void loadAndSettle() {
    while (t_ < c_.load_ramp_s + c_.settle_s) {
      advance(0.0, target_ * std::min(1.0, t_ / c_.load_ramp_s));
      if (sinkage() > c_.wall_depth_m) {
        char m[200];
        std::snprintf(
            m, sizeof m,
            "shear test: the bed does not carry %.0f Pa under the ring: its lid sank %.1f mm, past its "
            "walls' depth, within %.2f s",
            c_.normal_pressure_pa, 1e3 * sinkage(), t_);
        throw Error(m);
      }
    }
  }

  // Shear at shear_speed_m_s under the full load until shear_distance_m, sampling the stresses.
  void shear(ShearTestResult& out, const BevameterProgress& progress) {
    const double x_start = at_.x();
    const int per_sample = std::max(1, int(std::lround(c_.sample_s / dt_)));
    Sample s;
    int reported = 0;
    while (displacement(x_start) < c_.shear_distance_m) {
      advance(c_.shear_speed_m_s, target_);
      s.add(dem_.surface(si_).force_n, displacement(x_start), dem_.surface(si_).torque_nm);
      if (s.steps < per_sample) continue;
      const Eigen::Vector3d f = s.force / s.steps;
      out.curve.push_back({s.position / s.steps, shearStress(f, s.torque / s.steps), f.z() / area_});
      s.clear();
      const int tenth = int(10.0 * displacement(x_start) / c_.shear_distance_m);
      if (progress && tenth > reported) {
        reported = tenth;
        char line[160];
        std::snprintf(line, sizeof line, "shear %.1f kPa: j %.1f mm, tau %.1f kPa, sigma %.1f kPa",
                      1e-3 * c_.normal_pressure_pa, 1e3 * out.curve.back().displacement_m,
                      1e-3 * out.curve.back().shear_stress_pa, 1e-3 * out.curve.back().normal_stress_pa);
        progress(line);
      }
    }
  }

  // How far the lid is below the sand's mean surface [m].
  double sinkage() const { return surface_ - at_.z(); }

 private:
  // The ring's lid at its body origin, its walls or grousers reaching d below it. The square ring is an
  // open box turned upside down (its floor the lid).
  void makeRing() {
    if (annular_) {
      ring_ = std::make_shared<MeshSurface>(
          "shear_ring",
          makeAnnularRingMesh(c_.inner_radius_m, c_.outer_radius_m, c_.wall_depth_m, c_.grousers, 0.01), 5);
      return;
    }
    ring_ = std::make_shared<MeshSurface>(
        "shear_ring",
        makeOpenBoxMesh(Eigen::Vector3d(-ha_, -ha_, 0.0), Eigen::Vector3d(ha_, ha_, c_.wall_depth_m),
                        std::max(4, int(std::ceil(c_.side_m / 0.01)))),
        5);
    base_ = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  }

  // The ring hangs free vertically under a dead weight, the normal load with its mass (load / g, as the
  // wheel's rig does): the sand carries it at rest, and lifts it where the sand dilates as it shears (a
  // servo on the ring's height cannot follow the dilation: it holds 1.5-4 times the pressure asked
  // for). One step: sheared at `speed` (along x, or at the mean radius about z) under the vertical load
  // `load`.
  void advance(double speed, double load) {
    const double omega = annular_ ? speed / r_mean_ : 0.0;
    const Eigen::Vector3d v(annular_ ? 0.0 : speed, 0.0, vz_);
    setPose(*ring_, at_, Eigen::AngleAxisd(turned_, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_, v,
            Eigen::Vector3d(0.0, 0.0, omega));
    dem_.surface(si_).reference_point = at_;
    dem_.step();
    t_ += dt_;
    at_ += dt_ * v;
    turned_ += dt_ * omega;
    vz_ += (dem_.surface(si_).force_n.z() - load) / mass_ * dt_;
  }

  double displacement(double x_start) const { return annular_ ? turned_ * r_mean_ : at_.x() - x_start; }

  // The sand resists the shear: a force along -x on the square ring, a torque about -z on the annulus.
  double shearStress(const Eigen::Vector3d& f, const Eigen::Vector3d& torque) const {
    return annular_ ? -torque.z() / torque_per_pa_ : -f.x() / area_;
  }

  DemSystem& dem_;
  const ShearTestConfig& c_;
  const bool annular_;
  double ha_ = 0.0, surface_ = 0.0;
  std::shared_ptr<MeshSurface> ring_;
  Eigen::Matrix3d base_ = Eigen::Matrix3d::Identity();
  int si_ = -1;
  double dt_ = 0.0, area_ = 0.0, target_ = 0.0, r_mean_ = 0.0, torque_per_pa_ = 0.0, mass_ = 0.0;
  Eigen::Vector3d at_;   // the lid's centre
  double turned_ = 0.0;  // the annular ring's angle about z [rad]
  double vz_ = 0.0, t_ = 0.0;
};

}  // namespace

ShearTestResult runShearTest(DemSystem& dem, const BevameterSite& site, const ShearTestConfig& c,
                             const BevameterProgress& progress) {
  ValidationReport report;
  c.validate("shear", report);
  report.throwIfAny();
  ShearRun run(dem, site, c);
  ShearTestResult out;
  out.normal_pressure_pa = c.normal_pressure_pa;
  out.displaced_grains = run.setIn();
  run.loadAndSettle();
  if (progress) {
    char line[160];
    std::snprintf(
        line, sizeof line,
        "shear %.1f kPa (%s ring): set in (%zu grains displaced), lid %.1f mm below the sand's mean "
        "surface under load",
        1e-3 * c.normal_pressure_pa, shearRingName(c.ring), out.displaced_grains, 1e3 * run.sinkage());
    progress(line);
  }
  run.shear(out, progress);
  return out;
}

BekkerFit fitBekker(const std::vector<PlateTestResult>& plates, double min_sinkage_m) {
  std::vector<double> widths;
  for (const auto& pl : plates)
    if (std::find(widths.begin(), widths.end(), pl.width_m) == widths.end()) widths.push_back(pl.width_m);
  if (widths.size() < 2) throw Error("Bekker fit: needs plates of two widths or more (k_c and k_phi)");
  // ln p = a_i + n ln z: the pooled within-plate regression gives n, then a_i = mean(ln p - n ln z).
  struct Curve {
    std::vector<double> lz, lp;
    double mz = 0, mp = 0;
  };
  std::vector<Curve> curves;
  for (const auto& pl : plates) {
    Curve cv;
    for (const auto& q : pl.curve)
      if (q.sinkage_m >= min_sinkage_m && q.pressure_pa > 0.0) {
        cv.lz.push_back(std::log(q.sinkage_m));
        cv.lp.push_back(std::log(q.pressure_pa));
      }
    if (cv.lz.size() < 3) {
      char m[160];
      std::snprintf(m, sizeof m, "Bekker fit: the %.3f m plate has %zu loaded points past %.1f mm (needs 3)",
                    pl.width_m, cv.lz.size(), 1e3 * min_sinkage_m);
      throw Error(m);
    }
    for (std::size_t k = 0; k < cv.lz.size(); ++k) cv.mz += cv.lz[k], cv.mp += cv.lp[k];
    cv.mz /= cv.lz.size();
    cv.mp /= cv.lz.size();
    curves.push_back(cv);
  }
  double sxy = 0.0, sxx = 0.0;
  for (const auto& cv : curves)
    for (std::size_t k = 0; k < cv.lz.size(); ++k) {
      sxy += (cv.lz[k] - cv.mz) * (cv.lp[k] - cv.mp);
      sxx += (cv.lz[k] - cv.mz) * (cv.lz[k] - cv.mz);
    }
  if (!(sxx > 0.0)) throw Error("Bekker fit: the sinkages do not vary");
  BekkerFit f;
  f.n = sxy / sxx;
  double sq = 0.0;
  // k_eq = k_c / b + k_phi: least squares over the plates.
  double s1 = 0, sx = 0, sy = 0, sxx2 = 0, sxy2 = 0;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Curve& cv = curves[i];
    const double a = cv.mp - f.n * cv.mz;
    f.k_eq.push_back(std::exp(a));
    for (std::size_t k = 0; k < cv.lz.size(); ++k) {
      const double e = cv.lp[k] - (a + f.n * cv.lz[k]);
      sq += e * e;
      ++f.points;
    }
    const double x = 1.0 / plates[i].width_m, y = f.k_eq.back();
    s1 += 1, sx += x, sy += y, sxx2 += x * x, sxy2 += x * y;
  }
  const double det = s1 * sxx2 - sx * sx;
  f.k_c = (s1 * sxy2 - sx * sy) / det;
  f.k_phi = (sy - f.k_c * sx) / s1;
  if (f.k_c < 0.0) {
    // The wider plates read as stiff or stiffer: the least squares with k_c >= 0 puts k_c = 0 and k_phi
    // at the moduli's mean (a cohesionless sand's k_c is about 0; a floor under a shallow bed stiffens
    // the wider plate).
    f.k_c_unconstrained = f.k_c;
    f.k_c = 0.0;
    f.k_phi = sy / s1;
  }
  f.rms_log_error = std::sqrt(sq / f.points);
  return f;
}

ShearFit fitJanosiHanamoto(const std::vector<ShearTestResult>& tests) {
  if (tests.size() < 2) throw Error("Janosi-Hanamoto fit: needs shear tests at two normal pressures or more");
  ShearFit f;
  for (const auto& t : tests) {
    if (t.curve.size() < 5) throw Error("Janosi-Hanamoto fit: a shear test has fewer than 5 points");
    double sigma = 0.0;
    for (const auto& q : t.curve) sigma += q.normal_stress_pa;
    f.normal_pa.push_back(sigma / t.curve.size());
  }
  // For a K, each test's tau_max is linear least squares of tau on g = 1 - exp(-j / K); K minimises
  // the squared error over all tests (golden-section search on ln K).
  auto fitPeaks = [&](double k, std::vector<double>* peaks) {
    double sq = 0.0;
    for (std::size_t i = 0; i < tests.size(); ++i) {
      double sgg = 0.0, stg = 0.0;
      for (const auto& q : tests[i].curve) {
        const double g = 1.0 - std::exp(-q.displacement_m / k);
        sgg += g * g;
        stg += q.shear_stress_pa * g;
      }
      const double peak = sgg > 0.0 ? stg / sgg : 0.0;
      for (const auto& q : tests[i].curve) {
        const double e = q.shear_stress_pa - peak * (1.0 - std::exp(-q.displacement_m / k));
        sq += e * e;
      }
      if (peaks) peaks->push_back(peak);
    }
    return sq;
  };
  double lo = std::log(1e-5), hi = std::log(0.5);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  double fa = fitPeaks(std::exp(a), nullptr), fb = fitPeaks(std::exp(b), nullptr);
  for (int it = 0; it < 120; ++it) {
    if (fa < fb) {
      hi = b, b = a, fb = fa;
      a = hi - g * (hi - lo);
      fa = fitPeaks(std::exp(a), nullptr);
    } else {
      lo = a, a = b, fa = fb;
      b = lo + g * (hi - lo);
      fb = fitPeaks(std::exp(b), nullptr);
    }
  }
  f.shear_modulus_m = std::exp(0.5 * (lo + hi));
  const double sq = fitPeaks(f.shear_modulus_m, &f.peak_pa);
  int n = 0;
  for (const auto& t : tests) n += int(t.curve.size());
  f.rms_error_pa = std::sqrt(sq / n);
  // Mohr-Coulomb through the fitted tau_max against the normal stress each test held.
  double s1 = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const double x = f.normal_pa[i], y = f.peak_pa[i];
    s1 += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double det = s1 * sxx - sx * sx;
  if (!(std::abs(det) > 1e-12 * sxx * s1))
    throw Error("Janosi-Hanamoto fit: the tests' normal stresses do not differ");
  const double tan_phi = (s1 * sxy - sx * sy) / det;
  f.cohesion_pa = (sy - tan_phi * sx) / s1;
  f.friction_angle_deg = std::atan(tan_phi) * 180.0 / M_PI;
  return f;
}

}  // namespace core
}  // namespace fedem_terramechanics
