#include "fedem_terramechanics/core/dem/surface_neighbor_list.h"

#include <algorithm>

namespace fedem_terramechanics {
namespace core {

bool SurfaceNeighborList::canCarry(const MeshSurface& m, const Carry& carry) {
  const SurfaceNeighborList& prev = carry.previous;
  return prev.built_ && carry.order.size() == carry.keep.size() &&
         (prev.pose_.matrix().array() == m.pose().matrix().array()).all();
}

void SurfaceNeighborList::build(const MeshSurface& m, const Particles& p, double skin_m, const Carry* carry,
                                const std::vector<Eigen::Vector3d>* moved_from) {
  const std::size_t n = p.size();
  if (moved_from && moved_from->size() != n) moved_from = nullptr;
  if (carry && (&carry->previous == this || !canCarry(m, *carry) || carry->order.size() != n))
    carry = nullptr;
  // The previous list's entry of every old particle (-1: none).
  std::vector<int> old_entry;
  if (carry) {
    const SurfaceNeighborList& prev = carry->previous;
    old_entry.assign(prev.built_for_, -1);
    for (std::size_t e = 0; e < prev.particle_.size(); ++e)
      old_entry[std::size_t(prev.particle_[e])] = int(e);
  }
  pose_ = m.pose();
  built_for_ = n;
  built_ = true;
  particle_.clear();
  triangle_.clear();
  begin_.assign(1, 0);
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // The mesh's world box grown by the largest reach: a particle outside it touches nothing.
  Eigen::AlignedBox3d world = m.worldBounds();
  if (n == 0) return;
  const double stray = moved_from ? 0.5 * skin_m : 0.0;  // the most a particle is from moved_from
  world.min().array() -= r_max + skin_m + stray;
  world.max().array() += r_max + skin_m + stray;
  const Eigen::Isometry3d to_body = m.pose().inverse();
  // Fixed chunks of particles, each filled on its own and joined in order: the same list on any
  // number of threads.
  struct Chunk {
    std::vector<int> particle, count, triangle;
  };
  const std::size_t chunk_size = 2048;
  std::vector<Chunk> chunks((n + chunk_size - 1) / chunk_size);
#pragma omp parallel for schedule(dynamic, 1) if (n > 4096)
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    Chunk& ch = chunks[k];
    std::vector<int> found;
    const std::size_t end = std::min(n, (k + 1) * chunk_size);
    for (std::size_t i = k * chunk_size; i < end; ++i) {
      if (carry && carry->keep[i]) {  // its old entries, as they were
        const int old = carry->order[i];
        const int e = old >= 0 && std::size_t(old) < old_entry.size() ? old_entry[std::size_t(old)] : -1;
        if (e < 0) continue;
        const SurfaceNeighborList& prev = carry->previous;
        ch.particle.push_back(int(i));
        ch.count.push_back(prev.triangleCount(e));
        ch.triangle.insert(ch.triangle.end(), prev.triangles(e), prev.triangles(e) + prev.triangleCount(e));
        continue;
      }
      if (!world.contains(p.position[i])) continue;
      const double reach =
          p.radius[i] + skin_m + (moved_from ? (p.position[i] - (*moved_from)[i]).norm() : 0.0);
      m.candidates(p.position[i], reach, found);
      if (found.empty()) continue;
      // Keep only triangles really within reach (the grid cells are coarse).
      const Eigen::Vector3d c = to_body * p.position[i];
      int kept = 0;
      for (int t : found) {
        const auto& tri = m.mesh().triangles[t];
        const ClosestPoint cp = closestPointOnTriangle(c, m.mesh().vertices[tri[0]],
                                                       m.mesh().vertices[tri[1]], m.mesh().vertices[tri[2]]);
        if ((c - cp.point).squaredNorm() < reach * reach) {
          ch.triangle.push_back(t);
          ++kept;
        }
      }
      if (kept == 0) continue;
      ch.particle.push_back(int(i));
      ch.count.push_back(kept);
    }
  }
  for (const Chunk& ch : chunks) {
    particle_.insert(particle_.end(), ch.particle.begin(), ch.particle.end());
    triangle_.insert(triangle_.end(), ch.triangle.begin(), ch.triangle.end());
    for (int c : ch.count) begin_.push_back(begin_.back() + c);
  }
}

void SurfaceNeighborList::clear() {
  built_ = false;
  particle_.clear();
  triangle_.clear();
  begin_.assign(1, 0);
}

int SurfaceNeighborList::firstEntryFrom(int i) const {
  return int(std::lower_bound(particle_.begin(), particle_.end(), i) - particle_.begin());
}

std::size_t SurfaceNeighborList::bytes() const {
  return (particle_.capacity() + begin_.capacity() + triangle_.capacity()) * sizeof(int);
}

}  // namespace core
}  // namespace fedem_terramechanics
