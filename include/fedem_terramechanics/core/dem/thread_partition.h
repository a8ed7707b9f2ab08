// The threads' shares of a step's work: contiguous runs of x-slabs (and so of particles, which are
// in cell order), balanced by an estimate of each slab's work. Every parallel loop of a step hands a
// thread the same share, so a particle's data stays in the cache of the core that works on it from
// one loop to the next and from step to step. (A dynamic schedule, slab by slab, sent each slab to
// whichever thread was free: the data moved between the two cores' caches at every loop, and on
// this VM the second thread then gained nothing at 10,000 spheres.) A thread done with its share
// takes over what is left of another's from its far end (slab_claims.h): what the split got wrong,
// or a core the VM paused, costs a few slabs moved rather than a wait at the barrier.
//
// The estimate is corrected by what the parts took (learn()): a part that took longer than its
// weight's share had its slabs' work underestimated, and their weights grow for the next split.
//
// Which thread computes what never changes a result: the pair loop's slabs of one parity write
// disjoint particles, and every sum that enters the state is kept per slab or per block and added
// in order (dem_system.h).
#pragma once

#include <cstddef>
#include <vector>

namespace fedem_terramechanics {
namespace core {

class ThreadPartition {
 public:
  /// Splits slabs [0, weights.size()) into `parts` contiguous runs of nearly equal total weight
  /// (weights >= 0, each times its slab's learnt factor; an all-zero set is split by slab count).
  /// slab_begin[s] is the first particle of slab s, slab_begin.back() the particle count (size
  /// weights.size() + 1).
  void balance(const std::vector<double>& weights, const std::vector<int>& slab_begin, int parts);
  /// Learns from the seconds each part of the last balance() took (one per part): the factors of a
  /// slow part's slabs grow, a fast part's shrink, by half the part's deviation from the mean cost
  /// per unit of weight (within [1/8, 8]). Nothing is learnt from a split by even(), a wrong count or
  /// a part with no weight or no time; the factors start again at 1 when the slab count changes.
  void learn(const std::vector<double>& seconds);
  /// Slab s's learnt factor (1 until learnt).
  double factor(int s) const { return std::size_t(s) < factors_.size() ? factors_[std::size_t(s)] : 1.0; }
  /// Splits particles [0, n) into `parts` runs of equal length (no slabs known yet).
  void even(std::size_t n, int parts);

  int parts() const { return int(slab_bounds_.size()) - 1; }
  std::size_t particleCount() const { return particle_bounds_.empty() ? 0 : particle_bounds_.back(); }
  /// Slabs [slabBegin(t), slabBegin(t + 1)) are part t's (empty for even()).
  int slabBegin(int t) const { return slab_bounds_[std::size_t(t)]; }
  /// Particles [particleBegin(t), particleBegin(t + 1)) are part t's.
  std::size_t particleBegin(int t) const { return particle_bounds_[std::size_t(t)]; }
  /// Part t's blocks of `block` particles: those whose first particle lies in part t's particles.
  std::size_t blockBegin(int t, std::size_t block) const { return (particleBegin(t) + block - 1) / block; }

 private:
  std::vector<int> slab_bounds_{0};
  std::vector<std::size_t> particle_bounds_{0};
  std::vector<double> factors_;      // per slab, learnt
  std::vector<double> used_;         // the weights the last balance() split by (empty after even())
  std::vector<double> part_weight_;  // learn()'s sums per part (kept: a step allocates nothing)
};

}  // namespace core
}  // namespace fedem_terramechanics
