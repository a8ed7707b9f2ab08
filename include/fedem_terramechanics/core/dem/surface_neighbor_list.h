// Sphere-surface contact detection kept between rebuilds: for one surface, the particles that have
// triangles within their radius + skin, and those triangles.
//
// Sparse (only particles near the surface have an entry) and ordered by particle index, so that a loop
// over particles in order walks it with a cursor. Each surface has its own list: a moving wheel
// rebuilds only its own, only for the particles inside its world box, and the fixed bin walls rebuild
// only when the particles are re-sorted.
#pragma once

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fedem_terramechanics/core/dem/particles.h"
#include "fedem_terramechanics/core/engine_build.h"
#include "fedem_terramechanics/core/geometry/mesh_surface.h"

namespace fedem_terramechanics {
namespace core {

class SurfaceNeighborList {
 public:
  /// The entries a rebuild may take over from the previous list instead of searching again: after a
  /// re-sort, particle k was particle order[k] of `previous`, and keep[k] says its old entries still
  /// hold (it has not moved far enough to reach another triangle). Used only when `previous` was built
  /// for the old particles at the surface's present pose.
  struct Carry {
    const SurfaceNeighborList& previous;
    const std::vector<int>& order;
    const std::vector<std::uint8_t>& keep;
  };

  /// Lists, for every particle, the triangles of `surface` within radius + skin at the surface's
  /// present pose (particles outside its world box, grown by their reach, are not searched).
  /// `moved_from` (when given, one per particle): where the pair list was built. Between its rebuilds a
  /// particle strays up to half the skin from there in any direction, so each reach grows by how far
  /// it already is from it: the list then holds until the pair list's next rebuild however it moves.
  void build(const MeshSurface& surface, const Particles& p, double skin_m, const Carry* carry = nullptr,
             const std::vector<Eigen::Vector3d>* moved_from = nullptr);
  /// Whether `carry` can be used for this surface now (see Carry).
  static bool canCarry(const MeshSurface& surface, const Carry& carry);
  /// Forgets the list (the particles were reordered or removed): valid() is false until build().
  void clear();
  /// Built for `n` particles and not cleared since.
  bool valid(std::size_t n) const { return built_ && built_for_ == n; }
  /// The surface's pose at the last build.
  const Eigen::Isometry3d& builtPose() const { return pose_; }

  /// Entries are in increasing particle order; the first entry whose particle is >= i.
  int firstEntryFrom(int i) const;
  int entryCount() const { return int(particle_.size()); }
  int particle(int e) const { return particle_[std::size_t(e)]; }
  const int* triangles(int e) const { return triangle_.data() + begin_[std::size_t(e)]; }
  int triangleCount(int e) const { return begin_[std::size_t(e) + 1] - begin_[std::size_t(e)]; }
  std::size_t bytes() const;

 private:
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  std::vector<int> particle_, begin_{0}, triangle_;
  std::size_t built_for_ = 0;
  bool built_ = false;
};

}  // namespace core
}  // namespace fedem_terramechanics
