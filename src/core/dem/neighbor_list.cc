#include "fedem_terramechanics/core/dem/neighbor_list.h"

#include <algorithm>
#include <cmath>

namespace fedem_terramechanics {
namespace core {

int NeighborList::Grid::cellOf(const Eigen::Vector3d& x, Eigen::Array3i* out) const {
  Eigen::Array3i c;
  for (int k = 0; k < 3; ++k) {
    const double f = (x[k] - lo[k]) / cell;
    c[k] = !(f > 0.0) ? 0 : (f >= dims[k] - 1 ? dims[k] - 1 : int(f));  // NaN and outliers: border cells
  }
  if (out) *out = c;
  return (c[0] * dims[1] + c[1]) * dims[2] + c[2];  // x slowest
}

NeighborList::Grid NeighborList::grid(const Particles& p, const Eigen::Vector3d& lo,
                                      const Eigen::Vector3d& hi) const {
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  Grid g;
  g.lo = lo;
  g.cell = std::max(2.0 * r_max + skin_m_, 1e-9);
  for (int k = 0; k < 3; ++k)
    g.dims[k] = std::max(1, std::min(1 << 20, int(std::floor((hi[k] - lo[k]) / g.cell)) + 1));
  return g;
}

std::vector<int> NeighborList::cellOrder(const Particles& p, const Eigen::Vector3d& lo,
                                         const Eigen::Vector3d& hi) const {
  // Counting sort by cell, stable: within a cell, particles keep their order.
  const Grid g = grid(p, lo, hi);
  const std::size_t n = p.size(), n_cells = std::size_t(g.dims[0]) * g.dims[1] * g.dims[2];
  std::vector<int> cell_of(n), start(n_cells + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = g.cellOf(p.position[i]);
    ++start[std::size_t(cell_of[i]) + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  for (std::size_t i = 0; i < n; ++i) order[std::size_t(start[std::size_t(cell_of[i])]++)] = int(i);
  return order;
}

void NeighborList::build(const Particles& p) {
  if (p.size() == 0) return build(p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  Eigen::Vector3d lo = p.position[0], hi = lo;
  for (const auto& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  build(p, lo, hi);
}

void NeighborList::build(const Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const std::size_t n = p.size();
  offsets_.assign(n + 1, 0);
  neighbors_.clear();
  built_at_ = p.position;
  ++builds_;
  const Grid g = grid(p, lo, hi);
  const std::size_t n_cells = std::size_t(g.dims[0]) * g.dims[1] * g.dims[2];
  // Counting sort into cells (stable: within a cell, particles keep their order).
  std::vector<int> cell_of(n), start(n_cells + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = g.cellOf(p.position[i]);
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[cell_of[i]]++] = int(i);
  }
  // x-slabs: first particle index whose cell x index is >= s (meaningful when p is in cell order).
  slab_start_.assign(g.dims[0] + 1, int(n));
  for (int i = int(n) - 1; i >= 0; --i) slab_start_[cell_of[i] / (g.dims[1] * g.dims[2])] = i;
  for (int s = g.dims[0] - 1; s >= 0; --s) slab_start_[s] = std::min(slab_start_[s], slab_start_[s + 1]);
  // In cell order (as after a re-sort) every particle of a later cell has a larger index, so a row
  // needs only its own cell and the 13 later cells of the stencil: each pair is looked at once.
  const bool sorted = std::is_sorted(cell_of.begin(), cell_of.end());
  // Rows in fixed chunks of particles, each filled on its own and copied in place: the same list on
  // any number of threads.
  const std::size_t chunk_size = 1024, n_chunks = (n + chunk_size - 1) / chunk_size;
  std::vector<std::vector<int>> chunk_rows(n_chunks);
#pragma omp parallel for schedule(dynamic, 1) if (n > 4096)
  for (std::size_t ch = 0; ch < n_chunks; ++ch) {
    std::vector<int>& rows = chunk_rows[ch];
    rows.reserve(chunk_size * 8);
    const std::size_t end = std::min(n, (ch + 1) * chunk_size);
    for (std::size_t i = ch * chunk_size; i < end; ++i) {
      Eigen::Array3i c;
      g.cellOf(p.position[i], &c);
      const std::size_t first = rows.size();
      for (int x = std::max(0, c[0] - 1); x <= std::min(g.dims[0] - 1, c[0] + 1); ++x)
        for (int y = std::max(0, c[1] - 1); y <= std::min(g.dims[1] - 1, c[1] + 1); ++y)
          for (int z = std::max(0, c[2] - 1); z <= std::min(g.dims[2] - 1, c[2] + 1); ++z) {
            const int cell = (x * g.dims[1] + y) * g.dims[2] + z;
            if (sorted && cell < cell_of[i]) continue;
            for (int k = start[cell]; k < start[cell + 1]; ++k) {
              const int j = order[k];
              if (j <= int(i)) continue;
              const double reach = p.radius[i] + p.radius[j] + skin_m_;
              if ((p.position[j] - p.position[i]).squaredNorm() < reach * reach) rows.push_back(j);
            }
          }
      std::sort(rows.begin() + first, rows.end());
      offsets_[i + 1] = int(rows.size() - first);  // the row's length for now
    }
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  neighbors_.resize(std::size_t(offsets_[n]));
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::size_t ch = 0; ch < n_chunks; ++ch)
    std::copy(chunk_rows[ch].begin(), chunk_rows[ch].end(), neighbors_.begin() + offsets_[ch * chunk_size]);
  fillOwners();
}

void NeighborList::fillOwners() {
  owners_.resize(neighbors_.size());
  const std::size_t n = offsets_.empty() ? 0 : offsets_.size() - 1;
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::size_t i = 0; i < n; ++i)  // (a row outside the list, from a bad restore, is left out)
    for (int k = std::max(offsets_[i], 0); k < std::min(offsets_[i + 1], int(owners_.size())); ++k)
      owners_[std::size_t(k)] = int(i);
}

bool NeighborList::needsRebuild(const Particles& p) const {
  if (built_at_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin_m_ * skin_m_;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!((p.position[i] - built_at_[i]).squaredNorm() <= limit2)) return true;
  return false;
}

std::size_t NeighborList::bytes() const {
  return offsets_.capacity() * sizeof(int) + neighbors_.capacity() * sizeof(int) +
         owners_.capacity() * sizeof(int) + built_at_.capacity() * sizeof(Eigen::Vector3d) +
         slab_start_.capacity() * sizeof(int);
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
