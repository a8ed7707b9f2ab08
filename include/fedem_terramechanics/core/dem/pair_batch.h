// Sphere-sphere contacts evaluated in batches: the DEM's hot loop.
//
// The pair loop runs in three passes over a chunk of the neighbour list: (1) the pairs that touch are
// gathered into a batch (their indices, structure of arrays), (2) the contact law is evaluated for
// the batch a block of pairs at a time: the block's inputs (velocities, radii, masses, springs) are
// copied into a PairBlock, branch-free loops that the compiler vectorises read and write that (and
// the batch's x_j - x_i) alone, a scalar one cuts the sliding contacts' forces to the friction limit,
// and the springs are copied back to their entries; and (3) the block's forces and torques are added
// to the particles in list order (so the sums, and so the run, do not depend on the batch or block
// size or the vector width). The physics is hertzMindlinKernel's, the law evaluateHertzMindlin gives
// for one contact; test_pair_batch checks one against the other.
#pragma once

#include <cstdint>
#include <vector>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"
#include "fedem_terramechanics/core/contact/rolling_resistance.h"
#include "fedem_terramechanics/core/dem/particles.h"

namespace fedem_terramechanics {
namespace core {

/// A batch of touching pairs, as the gatherer finds them.
struct PairBatch {
  // The pair (i < j), its neighbour-list entry (for the spring), and x_j - x_i (the gatherer has it
  // from the touch test; evaluating reads it instead of gathering both positions again).
  std::vector<int> i, j, entry;
  std::vector<double> dx, dy, dz;
  std::size_t size = 0;

  /// Room for n pairs (keeps what it holds).
  void reserve(std::size_t n);
  void clear() { size = 0; }
};

/// The law's inputs and results for up to kCapacity consecutive pairs of a batch, as fixed arrays in
/// one block: the law's loops address them all from one register (with an array each, they ran out of
/// registers), and the block stays in the L1 cache between the copy in, the law, and the additions.
struct PairBlock {
  static constexpr int kCapacity = 64;
  // Results: force on j, c = n x F (torque on i is -R_i' c, on j -R_j' c, R' = R - overlap / 2),
  // R_i', R_j', the rolling-resistance torque on i, R*, and overlap / min(R_i, R_j).
  alignas(64) double fx[kCapacity], fy[kCapacity], fz[kCapacity], cx[kCapacity], cy[kCapacity], cz[kCapacity],
      arm_i[kCapacity], arm_j[kCapacity], mx[kCapacity], my[kCapacity], mz[kCapacity], r_eff[kCapacity],
      overlap_frac[kCapacity];
  // Inputs, copied from the particles and the springs before the law's vectorised loops (which then
  // read and write nothing by index: an indexed read needs a gather, an indexed write a scatter, and
  // AVX2 has no scatter; x_j - x_i they read from the batch's rows): v_j - v_i, w_i, w_j, radii,
  // masses, inertias (with rolling resistance), the shear spring and the rolling spring
  // (elastic-plastic rolling only). The loops reuse some rows as they go (v_j - v_i becomes the
  // contact's relative velocity, the springs the trial springs and then the new ones). And the unit
  // normal n, from i to j.
  double nx[kCapacity], ny[kCapacity], nz[kCapacity], dvx[kCapacity], dvy[kCapacity], dvz[kCapacity],
      wix[kCapacity], wiy[kCapacity], wiz[kCapacity], wjx[kCapacity], wjy[kCapacity], wjz[kCapacity],
      ri[kCapacity], rj[kCapacity], mi[kCapacity], mj[kCapacity], ii[kCapacity], ij[kCapacity], sx[kCapacity],
      sy[kCapacity], sz[kCapacity], qx[kCapacity], qy[kCapacity], qz[kCapacity];
  // Between the law's loops: the overlap, m*, the tangential stiffness, |F_n|, |g|^2 of the trial
  // tangential force, whether the contact slides (0 or 1), and the rows of those that do.
  double overlap[kCapacity], m_eff[kCapacity], s_t[kCapacity], f_n[kCapacity], g2[kCapacity];
  int slides[kCapacity], sliding[kCapacity];
};

/// Appends to the batch the pairs (owners[k], neighbours[k]) of the neighbour-list entries k in
/// [k0, k1) whose spheres touch, with their entries and x_j - x_i, in entry order, and writes to
/// `opened` the entries of the pairs that do not touch and whose flag in `live` is set (their contact
/// has opened: the spring goes), returning how many. `live` has a flag, 0 or 1, per entry of the list: 1,
/// the entry's springs may be non-zero; every entry looked at gets its flag set to whether its pair
/// touches (so an entry whose pair did not touch before is not reported again, and its springs, zero,
/// are not read). With `active` given, pairs of two held spheres (frozen or asleep) are left out of
/// everything: their contact, spring and flag stay as they are. The batch and `opened` need room for
/// k1 - k0 + kGatherSlack more (the vector paths, AVX-512 eight entries at a time and AVX2 with FMA
/// four, store whole vectors past the last pair they keep).
/// Branch-free (whether a listed pair touches is a coin toss for the branch predictor). The touch test
/// is dx dx + dy dy + dz dz < (r_i + r_j)^2 as the compiler contracts it; the vector paths write the
/// same fused multiply-adds, fma(dz, dz, fma(dx, dx, dy dy)), that GCC makes of it (another order
/// rounds differently, and a pair within an ulp of touching then changes a run; tested).
constexpr int kGatherSlack = 8;
std::size_t gatherTouchingPairs(const int* owners, const int* neighbours, int k0, int k1, const Particles& p,
                                const std::uint8_t* active, PairBatch& batch, int* opened,
                                std::uint8_t* live);

/// The flags gatherTouchingPairs keeps, made from the springs: set where an entry's shear spring (or
/// rolling spring, when `rolling` is given) is not zero.
void liveFlagsFromSprings(const std::vector<Eigen::Vector3d>& shear,
                          const std::vector<Eigen::Vector3d>* rolling, std::vector<std::uint8_t>& live);

/// Zeroes the springs of the given entries (contacts that have opened), writing only those that are
/// not zero already (memory left clean where it can be). One test of the three components together:
/// a branch per entry.
void forgetSprings(const int* entries, std::size_t count, Eigen::Vector3d* springs);

/// Evaluates the law for the pairs [first, first + count) of the batch, or the first
/// PairBlock::kCapacity of them, into `block` (pair first + c is its row c), updating the springs
/// `shear` (indexed by entry); returns how many pairs it evaluated.
/// Rolling resistance is added when law.rolling_friction > 0: the constant directional torque (capped
/// at kRollingStopShare of the torque that stops the relative spin in one step), or the
/// elastic-plastic spring, whose per-contact torques `rolling` (indexed by entry, used only then) are
/// updated like the shear springs.
std::size_t evaluatePairBlock(const ContactLaw& law, const Particles& p, double dt_s, const PairBatch& batch,
                              std::size_t first, std::size_t count, PairBlock& block, Eigen::Vector3d* shear,
                              Eigen::Vector3d* rolling = nullptr);

}  // namespace core
}  // namespace fedem_terramechanics
