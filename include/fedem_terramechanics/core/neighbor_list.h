// Contact detection: a uniform cell grid (the seed's C-grid) builds a half neighbour list of every
// pair closer than r_i + r_j + skin; the list is rebuilt only when some particle has moved more than
// half the skin since the last build. Cost is linear in the particle count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "fedem_terramechanics/core/particles.h"

namespace fedem_terramechanics {
namespace core {

class NeighborList {
 public:
  explicit NeighborList(double skin_m) : skin_m_(skin_m) {}

  /// Rebuilds the list from the current positions (pairs i < j, CSR by i).
  void build(const Particles& p);
  /// True when some particle moved more than half the skin since the last build.
  bool needsRebuild(const Particles& p) const;

  std::size_t pairCount() const { return neighbors_.size(); }
  /// Neighbours j > i of particle i: indices [begin(i), begin(i + 1)) into neighbor().
  int begin(std::size_t i) const { return offsets_[i]; }
  int neighbor(int k) const { return neighbors_[k]; }
  double skin() const { return skin_m_; }
  int builds() const { return builds_; }

  /// All pairs (i < j) in the list, sorted: for tests against brute force.
  std::vector<std::pair<int, int>> pairs() const;

 private:
  double skin_m_;
  std::vector<int> offsets_;
  std::vector<int> neighbors_;
  std::vector<Eigen::Vector3d> built_at_;
  int builds_ = 0;
};

/// Every pair within r_i + r_j + skin by the O(N^2) loop, sorted (the reference for tests).
std::vector<std::pair<int, int>> bruteForcePairs(const Particles& p, double skin_m);

}  // namespace core
}  // namespace fedem_terramechanics
