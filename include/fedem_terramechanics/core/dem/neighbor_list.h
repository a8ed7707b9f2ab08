// Contact detection: a uniform cell grid (the seed's C-grid) builds a half neighbour list of every
// pair closer than r_i + r_j + skin; the list is rebuilt only when some particle has moved more than
// half the skin since the last build. Cells are 2 r_max + skin wide, so only the 27 surrounding cells
// are searched: the cost is linear in the particle count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "fedem_terramechanics/core/dem/particles.h"

namespace fedem_terramechanics {
namespace core {

class NeighborList {
 public:
  explicit NeighborList(double skin_m) : skin_m_(skin_m) {}

  /// Rebuilds the list (pairs i < j, CSR by i, each row sorted) on a grid over [lo, hi]; particles
  /// outside are counted in the border cells.
  void build(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  /// Same, on a grid over the particles' own bounds.
  void build(const Particles& p);
  /// The permutation that puts the particles in cell order, x the slowest index: new k = old order[k].
  std::vector<int> cellOrder(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  /// True when some particle moved more than half the skin since the last build.
  bool needsRebuild(const Particles& p) const;

  std::size_t pairCount() const { return neighbors_.size(); }
  /// Neighbours j > i of particle i: entries [begin(i), begin(i + 1)) of neighbor().
  int begin(std::size_t i) const { return offsets_[i]; }
  int neighbor(int k) const { return neighbors_[k]; }
  const int* neighbors() const { return neighbors_.data(); }
  /// The i of every entry (owners()[k] = i for k in [begin(i), begin(i + 1))): lets a loop run over a
  /// range of entries without walking the rows.
  const int* owners() const { return owners_.data(); }
  double skin() const { return skin_m_; }
  int builds() const { return builds_; }
  /// x-slabs of cells; with particles in cell order, slab s holds particles [slabBegin(s), slabBegin(s+1)).
  int slabCount() const { return int(slab_start_.size()) - 1; }
  int slabBegin(int s) const { return slab_start_[s]; }
  std::size_t bytes() const;

  /// The raw arrays, for state files (a restart with them is bit-exact).
  const std::vector<int>& offsets() const { return offsets_; }
  const std::vector<int>& neighborArray() const { return neighbors_; }
  const std::vector<Eigen::Vector3d>& builtAt() const { return built_at_; }
  const std::vector<int>& slabStarts() const { return slab_start_; }
  void restore(std::vector<int> offsets, std::vector<int> neighbors, std::vector<Eigen::Vector3d> built_at,
               std::vector<int> slab_start) {
    offsets_ = std::move(offsets);
    neighbors_ = std::move(neighbors);
    built_at_ = std::move(built_at);
    slab_start_ = std::move(slab_start);
    fillOwners();
  }

  /// All pairs (i < j) in the list, sorted: for tests against brute force.
  std::vector<std::pair<int, int>> pairs() const;

 private:
  void fillOwners();
  struct Grid {
    Eigen::Vector3d lo;
    double cell;
    Eigen::Array3i dims;
    int cellOf(const Eigen::Vector3d& x, Eigen::Array3i* c = nullptr) const;
  };
  Grid grid(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;

  double skin_m_;
  std::vector<int> offsets_;
  std::vector<int> neighbors_;
  std::vector<int> owners_;  // the i of each entry
  std::vector<Eigen::Vector3d> built_at_;
  std::vector<int> slab_start_;
  int builds_ = 0;
};

/// Every pair within r_i + r_j + skin by the O(N^2) loop, sorted (the reference for tests).
std::vector<std::pair<int, int>> bruteForcePairs(const Particles& p, double skin_m);

}  // namespace core
}  // namespace fedem_terramechanics
