// The velocity-Verlet half kicks of the spheres, over a range of them, with the per-particle sums
// the step needs from the same pass (gravity's work, the largest displacement, the guards' scan).
// In the engine's AVX2 and AVX-512 builds, four spheres at a time on the Vector3d arrays as flat rows
// of doubles: Eigen's Vector3d arithmetic (a two-lane packet and a scalar per operation) takes about
// three times the instructions, and the scalar loop is bound by them. Within one build both paths
// give the same velocities, spins and positions to the bit (the vector path's fused multiply-adds
// are those GCC contracts the scalar formulas into, as it does by default with FMA; a build with
// -ffp-contract=off would break that, and test HalfKicks would say so); the sums differ in rounding.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "fedem_terramechanics/core/dem/particles.h"

namespace fedem_terramechanics {
namespace core {

/// What the first half kick sums over its range.
struct FirstKickSums {
  double gravity_work = 0.0;  ///< sum of m g . dx [J]
  double max_disp2 = 0.0;     ///< largest |x - built_at|^2 (infinite for a non-finite one) [m^2]
};

/// Spheres [begin, end).
struct SphereRun {
  std::size_t begin = 0, end = 0;
};
/// Runs of held spheres at rest (v = w = 0, f = m g, t = 0), in order and apart: the first kick would
/// write what they hold and add nothing to its sums, so it may pass over them.
struct RestingRuns {
  const SphereRun* first = nullptr;
  const SphereRun* last = nullptr;  ///< one past the last
};

/// v += dt/(2m) f, w += dt/(2I) t, x += dt v for the active spheres of [begin, end), then f = m g and
/// t = 0 for the next force sum; held ones (active[i] == 0) get v = w = 0 and do not move. Adds to
/// `sums` (the displacement only where built_at, the positions the neighbour list was built at, is
/// given). The spheres of `resting` are passed over: the same results, bit for bit, sums included.
void firstHalfKickAndDrift(Particles& p, std::size_t begin, std::size_t end, const std::uint8_t* active,
                           double dt, const Eigen::Vector3d& gravity, const Eigen::Vector3d* built_at,
                           FirstKickSums& sums, RestingRuns resting = {});

/// What the second half kick needs, read from the configuration once per step.
struct SecondKickContext {
  double half_dt = 0.0, rest_speed2 = 0.0;
  Eigen::Array3d lo = Eigen::Array3d::Zero(), hi = Eigen::Array3d::Zero();  ///< the domain [m]
  bool remove_escaped = false;
  std::uint32_t* rest = nullptr;  ///< the sleep counters, when sleeping is on
  std::uint32_t rest_cap = 0;
};
/// What it sums: the kinetic energy, the largest v^2 (infinite for a non-finite one), the spheres
/// that are not finite or (when they are not removed) outside the domain, and those to remove.
struct SecondKickSums {
  double ke = 0.0, v2max = 0.0;
  int bad = 0, escaped = 0;
};

/// v += dt/(2m) f, w += dt/(2I) t for the active spheres of [begin, end) (held ones: v = w = 0), with
/// their sleep counters and their share of the guards' scan.
void secondHalfKick(Particles& p, std::size_t begin, std::size_t end, const std::uint8_t* active,
                    const SecondKickContext& c, SecondKickSums& sums);

}  // namespace core
}  // namespace fedem_terramechanics
