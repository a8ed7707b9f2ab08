#include "fedem_terramechanics/core/bed/consolidation.h"

#include <cmath>
#include <sstream>

#include "fedem_terramechanics/core/dem/dem_system.h"

namespace fedem_terramechanics {
namespace core {

void ConsolidationConfig::validate(const std::string& path, ValidationReport& r) const {
  r.require(max_time_s > 0.0 && max_time_s <= 1e3, path + ".max_time_s", max_time_s, "(0, 1e3]");
  r.require(check_interval_s > 0.0 && check_interval_s <= max_time_s, path + ".check_interval_s",
            check_interval_s, "(0, max_time_s]");
  r.require(ke_fraction > 0.0 && ke_fraction < 1.0, path + ".ke_fraction", ke_fraction, "(0, 1)");
  r.require(flat_window_s >= check_interval_s, path + ".flat_window_s", flat_window_s,
            "[check_interval_s, inf)");
  r.require(flat_fraction > 0.0 && flat_fraction < 1.0, path + ".flat_fraction", flat_fraction, "(0, 1)");
  r.require(min_time_s >= 0.0, path + ".min_time_s", min_time_s, "[0, inf)");
  r.require(packing_friction < 0.0 || (packing_friction <= 10.0 && std::isfinite(packing_friction)),
            path + ".packing_friction", packing_friction, "< 0 (off) or [0, 10]");
}

namespace {
// One stage: steps until steady or max_time_s. Steady is judged against the potential energy released
// since `reference_pe` (NaN: this stage's start): a second stage that only finishes what a first one
// did releases little of its own, and would otherwise never count as steady.
ConsolidationResult settle(DemSystem& dem, const ConsolidationConfig& c,
                           const std::function<void(const EnergySample&)>& progress, double reference_pe) {
  ConsolidationResult out;
  const double t0 = dem.time();
  const double pe0 = dem.potentialEnergy();
  const double pe_ref = std::isnan(reference_pe) ? pe0 : reference_pe;
  out.history.push_back({0.0, dem.particles().kineticEnergy(), pe0});
  const int window = std::max(1, int(std::lround(c.flat_window_s / c.check_interval_s)));
  double next = c.check_interval_s;
  while (true) {
    while (dem.time() - t0 + 0.5 * dem.config().time_step_s < next) dem.step();
    const EnergySample s{dem.time() - t0, dem.particles().kineticEnergy(), dem.potentialEnergy()};
    out.history.push_back(s);
    if (progress) progress(s);
    const double released = pe_ref - s.potential_j;
    const int n = int(out.history.size());
    if (s.time_s >= c.min_time_s && released > 0.0 && n > window) {
      const double flat = std::abs(out.history[n - 1 - window].potential_j - s.potential_j);
      if (s.kinetic_j < c.ke_fraction * released && flat < c.flat_fraction * released) {
        out.steady = true;
        std::ostringstream m;
        m << "steady after " << s.time_s << " s: kinetic energy " << s.kinetic_j << " J < " << c.ke_fraction
          << " x released " << released << " J, potential energy flat within " << flat << " J over "
          << c.flat_window_s << " s";
        out.reason = m.str();
        break;
      }
    }
    if (s.time_s + 1e-12 >= c.max_time_s) {
      std::ostringstream m;
      m << "not steady at max_time_s = " << c.max_time_s << " s: kinetic energy " << s.kinetic_j
        << " J, potential energy released " << released << " J";
      out.reason = m.str();
      break;
    }
    next += c.check_interval_s;
  }
  out.time_s = dem.time() - t0;
  return out;
}
}  // namespace

ConsolidationResult consolidate(DemSystem& dem, const ConsolidationConfig& c,
                                const std::function<void(const EnergySample&)>& progress) {
  ValidationReport report;
  c.validate("consolidation", report);
  report.throwIfAny();
  if (c.packing_friction >= 0.0) {
    // Dense packing: the spheres first slip into place with little friction, then settle with their own.
    const ContactPairParams own = dem.config().particle_contact;
    ContactPairParams packing = own;
    packing.friction = c.packing_friction;
    packing.rolling_friction = 0.0;
    ConsolidationConfig stage = c;
    stage.packing_friction = -1.0;
    dem.setParticleContact(packing);
    const double pe_start = dem.potentialEnergy();
    ConsolidationResult first = settle(dem, stage, progress, NAN);
    dem.setParticleContact(own);
    dem.resetEnergyBudget();
    // The second stage reports on the same clock as the first (its own restarts at zero).
    std::function<void(const EnergySample&)> later;
    if (progress)
      later = [&](const EnergySample& e) {
        EnergySample shifted = e;
        shifted.time_s += first.time_s;
        progress(shifted);
      };
    ConsolidationResult second = settle(dem, stage, later, pe_start);
    const double t_first = first.time_s;
    for (auto s : second.history) {
      s.time_s += t_first;
      first.history.push_back(s);
    }
    second.history = std::move(first.history);
    second.reason = "packed with friction " + std::to_string(c.packing_friction) + " (" + first.reason +
                    "), then with the sand's own: " + second.reason;
    second.time_s += t_first;
    return second;
  }
  return settle(dem, c, progress, NAN);
}

}  // namespace core
}  // namespace fedem_terramechanics
