#include "fedem_terramechanics/core/terrain/terrain_exchange.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

TerrainExchange::TerrainExchange(std::unique_ptr<Terrain> terrain, double step_s, double period_s,
                                 double max_overlap_fraction, double max_speed_m_s)
    : terrain_(std::move(terrain)),
      step_s_(step_s),
      period_s_(period_s),
      max_overlap_fraction_(max_overlap_fraction),
      max_speed_m_s_(max_speed_m_s) {
  if (!terrain_) throw ConfigError({"TerrainExchange: no terrain"});
  const double steps = std::round(period_s / step_s);
  if (!(step_s > 0.0) || !std::isfinite(period_s) || steps < 1.0 ||
      std::abs(steps * step_s - period_s) > 1e-9 * period_s) {
    std::ostringstream s;
    s << "the exchange period " << period_s << " s is not a whole number of the terrain's steps of " << step_s
      << " s";
    throw ConfigError({s.str()});
  }
  steps_ = int(steps);
}

WheelKinematics movedOn(const WheelKinematics& body, double t) {
  WheelKinematics k = body;
  const double angle = body.angular_velocity.norm() * t;
  if (angle > 0.0)
    k.pose.linear() =
        Eigen::AngleAxisd(angle, body.angular_velocity.normalized()).toRotationMatrix() * body.pose.linear();
  k.pose.translation() += t * body.linear_velocity;
  return k;
}

namespace {
bool finite(const WheelKinematics& k) {
  return k.pose.matrix().allFinite() && k.linear_velocity.allFinite() && k.angular_velocity.allFinite();
}
}  // namespace

void TerrainExchange::check(double t, const std::vector<TerrainForces>& forces) const {
  for (std::size_t b = 0; b < forces.size(); ++b) {
    const TerrainForces& f = forces[b];
    std::ostringstream s;
    s << "at t = " << t << " s: body " << b << ": ";
    if (!f.force_n.allFinite() || !f.torque_nm.allFinite())
      throw SimulationError(s.str() + "non-finite terrain force (diverged)");
    if (f.max_overlap_fraction > max_overlap_fraction_) {
      s << "contact overlap " << f.max_overlap_fraction
        << " of the radius exceeds guards.max_overlap_fraction = " << max_overlap_fraction_;
      throw SimulationError(s.str());
    }
  }
}

const std::vector<TerrainForces>& TerrainExchange::exchange(double stamp_s,
                                                            const std::vector<WheelKinematics>& bodies) {
  std::ostringstream why;
  if (std::abs(stamp_s - time()) > 1e-9 * std::max(period_s_, std::abs(time())) || !std::isfinite(stamp_s)) {
    why << "an exchange stamped t = " << stamp_s << " s; the terrain is at t = " << time()
        << " s (exchanges come in order, one period of " << period_s_ << " s apart)";
    throw Error(why.str());
  }
  if (bodies.size() != terrain_->bodyCount()) {
    why << "an exchange of " << bodies.size() << " bodies; the terrain carries " << terrain_->bodyCount();
    throw Error(why.str());
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    why << "body " << b << " of the exchange at t = " << stamp_s << " s ";
    if (!finite(bodies[b])) throw Error(why.str() + "has a pose or twist that is not finite");
    const double speed = bodies[b].linear_velocity.norm();
    if (speed > max_speed_m_s_) {
      why << "moves at " << speed << " m/s, faster than guards.max_speed_m_s = " << max_speed_m_s_;
      throw Error(why.str());
    }
    why.str("");
  }
  sums_.assign(bodies.size(), TerrainForces());
  means_.assign(bodies.size(), TerrainForces());
  for (int k = 0; k < steps_; ++k) {
    moved_.clear();
    for (const WheelKinematics& b : bodies) moved_.push_back(k == 0 ? b : movedOn(b, k * step_s_));
    terrain_->step(moved_, step_s_, step_forces_);
    check(stamp_s + k * step_s_, step_forces_);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      TerrainForces& sum = sums_[b];
      const TerrainForces& f = step_forces_[b];
      sum.force_n += f.force_n;
      sum.torque_nm += f.torque_nm;
      sum.gross_traction_n += f.gross_traction_n;
      sum.resistance_n += f.resistance_n;
      means_[b].contacts = f.contacts;
      means_[b].max_overlap_fraction = f.max_overlap_fraction;
      if (k == 0) means_[b].sinkage_m = f.sinkage_m;
    }
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) addMean(means_[b], sums_[b], steps_);
  ++exchanges_;
  return means_;
}

void TerrainExchange::saveState(ByteWriter& w) const {
  w.str(terrain_->modelName());
  w.i64(exchanges_);
  w.i64(steps_);
  terrain_->saveState(w);
}

void TerrainExchange::restoreState(ByteReader& r) {
  const std::string model = r.str();
  if (model != terrain_->modelName())
    throw Error("an exchange state of a '" + model + "' terrain; this exchange's is '" +
                terrain_->modelName() + "'");
  const std::int64_t exchanges = r.i64(), steps = r.i64();
  if (exchanges < 0 || steps != steps_) {
    std::ostringstream why;
    why << "an exchange state of " << steps << " steps per exchange; this exchange takes " << steps_;
    throw Error(why.str());
  }
  ByteWriter before;
  terrain_->saveState(before);
  try {
    terrain_->restoreState(r);
  } catch (const Error&) {
    ByteReader back(before.bytes(), "the terrain's state before the restore");
    terrain_->restoreState(back);
    throw;
  }
  exchanges_ = exchanges;
}

}  // namespace core
}  // namespace fedem_terramechanics
