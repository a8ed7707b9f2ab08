// What a step can leave alone of the held sand. With an active region or sleeping most of a bed is
// held still, and a held sphere's flag can change only where the region's edge, a moving surface's
// wake box or a woken neighbour reaches it; a held sphere that no active one touches ends its step as
// it began it (v = w = 0, f = m g, t = 0).
//
// The spheres are in cell order, the x-slabs of the neighbour grid contiguous runs of them; each slab
// is cut into chunks of at most kChunk spheres, a few neighbouring cells each. Per chunk this keeps what
// the last evaluation of the active flags found (the counts, the bounds of the centres, their side of
// the region), so that the next evaluation looks only at the chunks where a flag can change; per slab,
// which held no active sphere, so that the half kicks pass over the slabs where nothing can move. The
// flags, forces and trajectories are those of looking at every sphere, bit for bit.
//
// The records hold for one particle order: a re-sort, a new state or particles changed from outside
// make them invalid, and the next evaluation looks at every chunk.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "fedem_terramechanics/core/dem/half_kicks.h"

namespace fedem_terramechanics {
namespace core {

class RestingSlabs {
 public:
  static constexpr int kChunk = 64;
  /// What an evaluation of the flags found in one chunk.
  struct Record {
    std::uint32_t active = 0, sleeping = 0;
    Eigen::AlignedBox3d bounds;  ///< of the chunk's sphere centres
    std::uint8_t side = 0;       ///< those bounds against the region: kOutside, kInside or kAcross
  };
  static constexpr std::uint8_t kOutside = 0, kInside = 1, kAcross = 2;
  /// Where `bounds` lies against the region, the union of `regions`: kInside within one of them,
  /// kOutside meeting none, kAcross otherwise (also when it spans two that together hold it: its
  /// chunk is then looked at whenever the region moves, which is never wrong).
  static std::uint8_t sideOf(const Eigen::AlignedBox3d& bounds,
                             const std::vector<Eigen::AlignedBox3d>& regions) {
    if (regions.size() == 1) return sideOf(bounds, regions.front());  // (every chunk, every evaluation)
    bool meets = false;
    for (const auto& region : regions) {
      if (region.contains(bounds)) return kInside;
      meets = meets || region.intersects(bounds);
    }
    return meets ? kAcross : kOutside;
  }
  /// The same against one box.
  static std::uint8_t sideOf(const Eigen::AlignedBox3d& bounds, const Eigen::AlignedBox3d& region) {
    if (region.contains(bounds)) return kInside;
    return region.intersects(bounds) ? kAcross : kOutside;
  }

  /// Forgets every record (a re-sort, a restored state, particles changed from outside).
  void invalidate() { valid_ = first_kick_valid_ = at_rest_valid_ = false; }
  /// Whether the records describe the slabs starting at `slab_start` (slabs + 1 entries).
  bool valid(const std::vector<int>& slab_start) const { return valid_ && slab_start == slab_start_; }

  /// Starts an evaluation with the region, the union of `regions` (one infinite box without a region),
  /// and the moving surfaces' wake boxes: with valid records, lookAt() then says which chunks to
  /// evaluate; without, the chunks are made and every one is. `drift` >= 0: no sphere has moved more
  /// than that since the last evaluation, and no sleep counter has changed (a step's flags for its
  /// forces, after its drift).
  void beginEvaluation(const std::vector<int>& slab_start, const std::vector<Eigen::AlignedBox3d>& regions,
                       const std::vector<Eigen::AlignedBox3d>& moving, double drift = -1.0);
  int chunks() const { return int(chunk_start_.size()) - 1; }
  /// Chunk c's spheres: [chunkBegin(c), chunkBegin(c + 1)).
  int chunkBegin(int c) const { return chunk_start_[std::size_t(c)]; }
  /// Whether chunk c's flags may differ from its record: it has active spheres, a sphere of it was
  /// woken, it meets a moving surface's wake box, or the region has moved across it. After a drift,
  /// only a chunk with active spheres that may have crossed the region's edge or that meets a wake box
  /// (the edge of the zone within it may be anywhere).
  bool lookAt(int c) const;
  /// Chunk c as just evaluated.
  void record(int c, const Record& r) { records_[std::size_t(c)] = r; }
  /// The evaluation is complete: the totals over the chunks.
  void endEvaluation(std::size_t& active, std::size_t& sleeping);
  /// Sphere i had its sleep counter reset after the last evaluation.
  void woken(int i);

  /// The active spheres of slab s at the last evaluation.
  std::uint32_t slabActive(int s) const { return slab_active_[std::size_t(s)]; }

  /// The last evaluation gave the flags of a first half kick.
  void firstKickFlagsTaken();
  /// The forces and second half kicks of a step are done on the last evaluation's flags: the slabs
  /// whose spheres, and whose neighbour slabs' spheres, were all held now hold spheres at rest.
  void forcesDone();
  /// Whether every sphere of slab s was held in this step's first kick and is held in its forces: its
  /// second kick changes nothing.
  bool heldThroughout(int s) const {
    return first_kick_valid_ && first_kick_active_[std::size_t(s)] == 0 && slab_active_[std::size_t(s)] == 0;
  }
  /// For the first half kick on the present flags: the runs of spheres held and at rest, whose kick
  /// changes nothing (none while that is not known).
  void restingRuns(std::vector<SphereRun>& runs) const;

 private:
  // Whether spheres within `bounds`, moved by at most drift_, may have crossed the region's edge or
  // met a wake box.
  bool mayCross(const Eigen::AlignedBox3d& bounds) const;
  std::vector<int> slab_start_, chunk_start_, chunk_slab_;
  std::vector<Record> records_;  // per chunk
  std::vector<std::uint8_t> woken_;
  std::vector<std::uint32_t> slab_active_, first_kick_active_;
  std::vector<std::uint8_t> at_rest_;
  std::vector<Eigen::AlignedBox3d> regions_, moving_;  // the region last evaluated, and the wake boxes
  bool one_region_ = false;                            // of one box (the common case, tested directly),
  Eigen::AlignedBox3d region_;                         // that box
  bool region_moved_ = true;
  double drift_ = -1.0;  // since the last evaluation, when only the spheres have moved
  bool valid_ = false, first_kick_valid_ = false, at_rest_valid_ = false;
  bool evaluating_all_ = true;
};

}  // namespace core
}  // namespace fedem_terramechanics
