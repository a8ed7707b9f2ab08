// A terrain driven from outside, for co-simulation with a vehicle that lives in another simulator:
// each exchange brings every body's pose and twist at the exchange's start; the terrain is advanced
// over the exchange period in steps of its own, the bodies moving as given (the twist held), and
// answers each body's force, torque and traction sums as their means over the period, its contacts and
// largest overlap at the period's end, and its sinkage at the period's start. Exchanges are stamped
// with the terrain's time and must come in order; the same exchanges give the same answers, bit for
// bit.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "fedem_terramechanics/core/terrain/terrain.h"

namespace fedem_terramechanics {
namespace core {

class TerrainExchange {
 public:
  /// `step_s`: the terrain's own step (the scene's integrator step); `period_s`: the exchange period, a
  /// whole number of steps. Throws ConfigError otherwise, or without a terrain. The scene's guards, as
  /// the rig applies them to its wheel: a step at which a body's contact overlap exceeds
  /// `max_overlap_fraction` of the radius or its force is not finite stops the run (SimulationError);
  /// an exchange in which a body's centre moves faster than `max_speed_m_s` is refused.
  TerrainExchange(std::unique_ptr<Terrain> terrain, double step_s, double period_s,
                  double max_overlap_fraction = std::numeric_limits<double>::infinity(),
                  double max_speed_m_s = std::numeric_limits<double>::infinity());

  /// The exchange that starts at `stamp_s` (which must be time()) with `bodies` (one per body of the
  /// terrain: pose and twist, world frame); afterwards time() is stamp_s + period(). Throws Error for
  /// a stamp out of order, a count that is not the terrain's, a pose or twist that is not finite or a
  /// body faster than the guard (nothing stepped then); SimulationError when the terrain stops (a guard, a
  /// model's domain): time() is then not advanced and the run ends there, the terrain holding what its guard
  /// kept.
  const std::vector<TerrainForces>& exchange(double stamp_s, const std::vector<WheelKinematics>& bodies);

  /// The exchange's evolving state (the exchanges taken and the terrain's own state), for a state
  /// file; restored into an exchange made the same way, it goes on bit for bit. restoreState throws
  /// Error on contents that do not fit (the exchange is then as it was).
  void saveState(ByteWriter& w) const;
  void restoreState(ByteReader& r);

  double time() const { return double(exchanges_) * period_s_; }
  double period() const { return period_s_; }
  int stepsPerExchange() const { return steps_; }
  const Terrain& terrain() const { return *terrain_; }
  Terrain& terrain() { return *terrain_; }

 private:
  void check(double t, const std::vector<TerrainForces>& forces) const;

  std::unique_ptr<Terrain> terrain_;
  double step_s_, period_s_, max_overlap_fraction_, max_speed_m_s_;
  int steps_ = 1;
  long exchanges_ = 0;
  std::vector<WheelKinematics> moved_;
  std::vector<TerrainForces> step_forces_, sums_, means_;
};

/// `body` at its pose and twist moved on for t seconds with the twist held: the centre by v t, the
/// orientation turned by w t about the centre.
WheelKinematics movedOn(const WheelKinematics& body, double t_s);

}  // namespace core
}  // namespace fedem_terramechanics
