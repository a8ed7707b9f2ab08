#include "fedem_terramechanics/core/neighbor_list.h"

#include <algorithm>
#include <cmath>

namespace fedem_terramechanics {
namespace core {

void NeighborList::build(const Particles& p) {
  const std::size_t n = p.size();
  offsets_.assign(n + 1, 0);
  neighbors_.clear();
  built_at_ = p.position;
  ++builds_;
  if (n == 0) return;
  double r_max = 0.0;
  Eigen::Vector3d lo = p.position[0], hi = lo;
  for (std::size_t i = 0; i < n; ++i) {
    r_max = std::max(r_max, p.radius[i]);
    lo = lo.cwiseMin(p.position[i]);
    hi = hi.cwiseMax(p.position[i]);
  }
  const double cell = 2.0 * r_max + skin_m_;
  Eigen::Array3i dims;
  for (int k = 0; k < 3; ++k) dims[k] = std::max(1, int(std::floor((hi[k] - lo[k]) / cell)) + 1);
  const std::size_t n_cells = std::size_t(dims[0]) * dims[1] * dims[2];
  // Counting sort of particles into cells.
  std::vector<int> cell_of(n), start(n_cells + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Array3i c;
    for (int k = 0; k < 3; ++k) c[k] = std::min(dims[k] - 1, int((p.position[i][k] - lo[k]) / cell));
    cell_of[i] = (c[2] * dims[1] + c[1]) * dims[0] + c[0];
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = int(i);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int ci = cell_of[i];
    const int cx = ci % dims[0], cy = (ci / dims[0]) % dims[1], cz = ci / (dims[0] * dims[1]);
    const std::size_t first = neighbors_.size();
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= dims[2]) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= dims[1]) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = cx + dx;
          if (x < 0 || x >= dims[0]) continue;
          const int c = (z * dims[1] + y) * dims[0] + x;
          for (int k = start[c]; k < start[c + 1]; ++k) {
            const int j = order[k];
            if (j <= int(i)) continue;
            const double reach = p.radius[i] + p.radius[j] + skin_m_;
            if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach) neighbors_.push_back(j);
          }
        }
      }
    }
    std::sort(neighbors_.begin() + first, neighbors_.end());
    offsets_[i + 1] = int(neighbors_.size());
  }
}

bool NeighborList::needsRebuild(const Particles& p) const {
  if (built_at_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.position[i] - built_at_[i]).squaredNorm() > limit2) return true;
  return false;
}

std::vector<std::pair<int, int>> NeighborList::pairs() const {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i + 1 < offsets_.size(); ++i)
    for (int k = offsets_[i]; k < offsets_[i + 1]; ++k) out.emplace_back(int(i), neighbors_[k]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<int, int>> bruteForcePairs(const Particles& p, double skin) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + skin;
      if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach) out.emplace_back(int(i), int(j));
    }
  return out;
}

}  // namespace core
}  // namespace fedem_terramechanics
