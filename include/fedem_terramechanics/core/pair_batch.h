// Sphere-sphere contacts evaluated in batches: the DEM's hot loop.
//
// The pair loop runs in three passes over a block of the neighbour list: (1) the pairs that touch are
// gathered into a batch (their indices, structure of arrays), (2) the contact law is evaluated for
// the whole batch: its inputs (velocities, radii, masses, springs) are copied into the batch's own
// arrays, a branch-free loop that the compiler vectorises reads and writes those alone, and the
// springs are copied back to their entries; and (3)
// the forces and torques are added to the particles in list order (so the sums, and so the run, do
// not depend on the batch size or the vector width). The physics is hertzMindlinKernel's, the law
// evaluateHertzMindlin gives for one contact; test_pair_batch checks one against the other.
#pragma once

#include <cstdint>
#include <vector>

#include "fedem_terramechanics/core/hertz_mindlin.h"
#include "fedem_terramechanics/core/particles.h"
#include "fedem_terramechanics/core/rolling_resistance.h"

namespace fedem_terramechanics {
namespace core {

/// A batch of touching pairs and, after evaluatePairBatch, what their contacts do.
struct PairBatch {
  // In: the pair (i < j), its neighbour-list entry (for the spring), and x_j - x_i (the gatherer has
  // it from the touch test; evaluating reads it instead of gathering both positions again).
  std::vector<int> i, j, entry;
  std::vector<double> dx, dy, dz;
  // Out: force on j, c = n x F (torque on i is -R_i' c, on j -R_j' c, R' = R - overlap / 2),
  // R_i', R_j', the rolling-resistance torque on i, |F_n|, R*, and overlap / min(R_i, R_j).
  std::vector<double> fx, fy, fz, cx, cy, cz, arm_i, arm_j, mx, my, mz, normal_force, r_eff, overlap_frac;
  // The law's other inputs, copied from the particles and springs by evaluatePairBatch before its
  // vectorised loop: v_j - v_i, w_i, w_j, radii, masses, inertias (with rolling resistance), the shear
  // spring and the rolling spring (elastic-plastic rolling only), per pair.
  struct Inputs {
    std::vector<double> dvx, dvy, dvz, wix, wiy, wiz, wjx, wjy, wjz, ri, rj, mi, mj, ii, ij, sx, sy, sz, qx,
        qy, qz;
  } in;
  std::size_t size = 0;

  /// Room for n pairs (keeps what it holds).
  void reserve(std::size_t n);
  void clear() { size = 0; }
};

/// Appends to the batch the pairs (owners[k], neighbours[k]) of the neighbour-list entries k in
/// [k0, k1) whose spheres touch, with their entries and x_j - x_i, in entry order, and writes the
/// entries of the pairs that do not touch (their contact has opened: the spring goes) to `opened`,
/// returning how many. With `active` given, pairs of two held spheres (frozen or asleep) are left
/// out of both: their contact and spring stay as they are. The batch and `opened` need room for
/// k1 - k0 + kGatherSlack more (the vector path stores whole vectors past the last pair it keeps).
/// Branch-free (whether a listed pair touches is a coin toss for the branch predictor). The touch test
/// is dx dx + dy dy + dz dz < (r_i + r_j)^2 as the compiler contracts it; the vector path writes the
/// same fused multiply-adds, fma(dz, dz, fma(dx, dx, dy dy)), that GCC makes of it (another order
/// rounds differently, and a pair within an ulp of touching then changes a run; tested).
constexpr int kGatherSlack = 8;
std::size_t gatherTouchingPairs(const int* owners, const int* neighbours, int k0, int k1, const Particles& p,
                                const std::uint8_t* active, PairBatch& batch, int* opened);

/// Evaluates the law for every pair of the batch, updating the springs `shear` (indexed by entry).
/// Rolling resistance is added when law.rolling_friction > 0: the constant directional torque (capped
/// at kRollingStopShare of the torque that stops the relative spin in one step), or the
/// elastic-plastic spring, whose per-contact torques `rolling` (indexed by entry, used only then) are
/// updated like the shear springs.
void evaluatePairBatch(const ContactLaw& law, const Particles& p, double dt_s, PairBatch& batch,
                       Eigen::Vector3d* shear, Eigen::Vector3d* rolling = nullptr);

}  // namespace core
}  // namespace fedem_terramechanics
