#include "fedem_terramechanics/core/dem/resting_slabs.h"

#include <algorithm>

namespace fedem_terramechanics {
namespace core {

namespace {
bool sameBoxes(const std::vector<Eigen::AlignedBox3d>& a, const std::vector<Eigen::AlignedBox3d>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const auto& x, const auto& y) {
           return x.min() == y.min() && x.max() == y.max();
         });
}
}  // namespace

void RestingSlabs::beginEvaluation(const std::vector<int>& slab_start,
                                   const std::vector<Eigen::AlignedBox3d>& regions,
                                   const std::vector<Eigen::AlignedBox3d>& moving, double drift) {
  evaluating_all_ = !valid(slab_start);
  if (evaluating_all_) {
    slab_start_ = slab_start;
    chunk_start_.clear();
    chunk_slab_.clear();
    for (std::size_t s = 0; s + 1 < slab_start.size(); ++s)
      for (int i = slab_start[s]; i < slab_start[s + 1]; i += kChunk) {
        chunk_start_.push_back(i);
        chunk_slab_.push_back(int(s));
      }
    chunk_start_.push_back(slab_start.empty() ? 0 : slab_start.back());
    records_.assign(chunk_slab_.size(), Record{});
    woken_.assign(records_.size(), 0);
    slab_active_.assign(slab_start.empty() ? 0 : slab_start.size() - 1, 0);
    first_kick_valid_ = at_rest_valid_ = false;
  }
  region_moved_ = evaluating_all_ || !sameBoxes(regions, regions_);
  drift_ = !region_moved_ && sameBoxes(moving, moving_) && drift >= 0.0 ? drift : -1.0;
  regions_ = regions;
  moving_ = moving;
  one_region_ = regions_.size() == 1;
  if (one_region_) region_ = regions_.front();
}

bool RestingSlabs::lookAt(int c) const {
  if (evaluating_all_) return true;
  const Record& r = records_[std::size_t(c)];
  if (drift_ >= 0.0) return r.active > 0 && mayCross(r.bounds);
  if (r.active > 0 || woken_[std::size_t(c)]) return true;
  for (const auto& box : moving_)
    if (box.intersects(r.bounds)) return true;
  if (!region_moved_) return false;
  // A held sphere's flag follows the region only where the region's edge has crossed its chunk; its
  // sleeping count (of the asleep spheres inside) likewise.
  const std::uint8_t side = one_region_ ? sideOf(r.bounds, region_) : sideOf(r.bounds, regions_);
  return side == kAcross || side != r.side;
}

bool RestingSlabs::mayCross(const Eigen::AlignedBox3d& bounds) const {
  // The rules are those of the last evaluation and only the active spheres have moved, each by at
  // most drift_: their flags change, and their counters are reset, only where they may have crossed
  // the region's edge or a wake zone's. A zone's edge may lie anywhere in its box (wake_zone.h), so
  // a chunk that meets a box is looked at, even one wholly inside it. (Reach that no one of the
  // region's boxes holds is looked at, even where two of them together hold it.)
  Eigen::AlignedBox3d reach = bounds;
  reach.min().array() -= drift_;
  reach.max().array() += drift_;
  if (one_region_ ? !region_.contains(reach) : sideOf(reach, regions_) != kInside) return true;
  for (const auto& box : moving_)
    if (box.intersects(reach)) return true;
  return false;
}

void RestingSlabs::endEvaluation(std::size_t& active, std::size_t& sleeping) {
  active = sleeping = 0;
  std::fill(slab_active_.begin(), slab_active_.end(), 0);
  for (std::size_t c = 0; c < records_.size(); ++c) {
    active += records_[c].active;
    sleeping += records_[c].sleeping;
    slab_active_[std::size_t(chunk_slab_[c])] += records_[c].active;
  }
  std::fill(woken_.begin(), woken_.end(), 0);
  valid_ = true;
}

void RestingSlabs::woken(int i) {
  const auto c = std::upper_bound(chunk_start_.begin(), chunk_start_.end(), i) - chunk_start_.begin() - 1;
  if (c >= 0 && std::size_t(c) < woken_.size()) woken_[std::size_t(c)] = 1;
}

void RestingSlabs::firstKickFlagsTaken() {
  first_kick_active_ = slab_active_;
  first_kick_valid_ = valid_;
}

void RestingSlabs::forcesDone() {
  const std::size_t n = slab_active_.size();
  at_rest_.assign(n, 0);
  for (std::size_t s = 0; s < n; ++s)
    at_rest_[s] = slab_active_[s] == 0 && (s == 0 || slab_active_[s - 1] == 0) &&
                  (s + 1 == n || slab_active_[s + 1] == 0);
  at_rest_valid_ = valid_;
}

void RestingSlabs::restingRuns(std::vector<SphereRun>& runs) const {
  runs.clear();
  if (!valid_ || !at_rest_valid_ || at_rest_.size() != slab_active_.size()) return;
  for (std::size_t s = 0; s < slab_active_.size(); ++s) {
    const std::size_t begin = std::size_t(slab_start_[s]), end = std::size_t(slab_start_[s + 1]);
    if (begin >= end || slab_active_[s] != 0 || !at_rest_[s]) continue;
    if (!runs.empty() && runs.back().end == begin)
      runs.back().end = end;
    else
      runs.push_back({begin, end});
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
