// DemSystem's lists: the active flags, the neighbour list's rebuilds and re-sorts, and the surfaces'
// contact lists kept in step with them.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "seconds_since.h"

namespace fedem_terramechanics {
namespace core {

void DemSystem::updateActive(double drift) {
  const auto t0 = std::chrono::steady_clock::now();
  markActive(drift);
  timings_.active_s += seconds(t0);
}

void DemSystem::markActive(double drift) {
  const std::size_t n = state_.particles.size();
  const DemSleepConfig& sleep = config_.sleep;
  sleeping_count_ = 0;
  if (regions_.empty() && !sleep.enabled) {
    if (active_.size() != n || active_count_ != n) active_.assign(n, 1);
    active_count_ = n;
    resting_.invalidate();
    return;
  }
  if (sleep.enabled && rest_steps_.size() != n) {
    rest_steps_.assign(n, 0);
    resting_.invalidate();
  }
  if (active_.size() != n) resting_.invalidate();
  active_.resize(n);
  if (sleep.enabled) updateWakeZones();
  const ActiveRule rule = activeRule();
  const NeighborList& nl = state_.neighbors;
  const int slabs = nl.slabCount();
  if (slabs <= 0 || nl.slabStarts().size() != std::size_t(slabs) + 1 || nl.slabBegin(slabs) != int(n)) {
    resting_.invalidate();
    markEveryActive(rule);
    return;
  }
  if (!skip_resting_) resting_.invalidate();
  resting_.beginEvaluation(nl.slabStarts(), rule.regions, rule.moving, drift);
  std::vector<int>& todo = step_scratch_.flag_chunks;
  todo.clear();
  for (int c = 0; c < resting_.chunks(); ++c)
    if (resting_.lookAt(c)) todo.push_back(c);
  const int team = teamSize(n);
#pragma omp parallel for schedule(dynamic, 16) num_threads(team) if (team > 1 && todo.size() > 16)
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const int c = todo[k];
    resting_.record(
        c, markChunk(rule, std::size_t(resting_.chunkBegin(c)), std::size_t(resting_.chunkBegin(c + 1))));
  }
  resting_.endEvaluation(active_count_, sleeping_count_);
}

namespace {
bool moving(const MeshSurface& m) {
  return m.angularVelocity().squaredNorm() != 0.0 ||
         m.velocityAt(m.pose().translation()).squaredNorm() != 0.0;
}
}  // namespace

DemSystem::ActiveRule DemSystem::activeRule() const {
  const DemSleepConfig& sleep = config_.sleep;
  ActiveRule rule;
  rule.regions = regions_;
  if (rule.regions.empty())
    rule.regions.emplace_back(Eigen::Vector3d::Constant(-INFINITY), Eigen::Vector3d::Constant(INFINITY));
  Eigen::AlignedBox3d bounds;
  for (const auto& b : rule.regions) bounds.extend(b);
  rule.lo = bounds.min();
  rule.hi = bounds.max();
  if (!sleep.enabled) return rule;
  rule.asleep_after = std::uint32_t(sleep.rest_steps);
  // The moving surfaces' wake zones (updateWakeZones) and the world boxes around them.
  for (std::size_t si = 0; si < surfaces_.size(); ++si) {
    const MeshSurface& m = *surfaces_[si].surface;
    if (!moving(m)) continue;
    const WakeZone& zone = wake_zones_[si];
    Eigen::AlignedBox3d world = m.worldBounds();
    world.min().array() -= zone.reach();
    world.max().array() += zone.reach();
    rule.moving.push_back(world);
    rule.zones.push_back(&zone);
    rule.to_body.push_back(m.pose().inverse());
  }
  return rule;
}

void DemSystem::updateWakeZones() {
  // Only a moving surface has one (a bin never moves); it is made when the surface first moves. Its
  // reach is the wake distance and a sphere's radius: the sand a surface may touch stays awake (a
  // sphere is tested by its centre, but touched on its rim).
  const double reach = config_.sleep.wake_distance_m + max_radius_m_;
  wake_zones_.resize(surfaces_.size());
  for (std::size_t si = 0; si < surfaces_.size(); ++si) {
    const MeshSurface& m = *surfaces_[si].surface;
    if (moving(m) && (wake_zones_[si].surface() != &m || wake_zones_[si].reach() != reach))
      wake_zones_[si] = WakeZone(m, reach);
  }
}

namespace {
inline bool inside(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a.x() <= x.x()) & (x.x() <= b.x()) & (a.y() <= x.y()) & (x.y() <= b.y()) & (a.z() <= x.z()) &
         (x.z() <= b.z());
}
bool insideAny(const Eigen::Vector3d& x, const Eigen::AlignedBox3d* boxes, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    if (inside(x, boxes[k].min(), boxes[k].max())) return true;
  return false;
}
}  // namespace

RestingSlabs::Record DemSystem::markChunk(const ActiveRule& rule, std::size_t begin, std::size_t end) {
  // (Through local pointers: through the vectors, each flag's store, which may alias anything, made
  // the compiler reload every array's address.)
  const Eigen::Vector3d* const x = state_.particles.position.data();
  std::uint32_t* const rest = config_.sleep.enabled ? rest_steps_.data() : nullptr;
  std::uint8_t* const act = active_.data();
  const Eigen::AlignedBox3d* const boxes = rule.moving.data();
  const WakeZone* const* const zones = rule.zones.data();
  const Eigen::Isometry3d* const to_body = rule.to_body.data();
  const std::size_t n_boxes = rule.moving.size();
  const Eigen::AlignedBox3d* const regions = rule.regions.data();
  const std::size_t n_regions = rule.regions.size();
  std::uint32_t active = 0, sleeping = 0;
  Eigen::Array3d lo = Eigen::Array3d::Constant(INFINITY), hi = -lo;
  for (std::size_t i = begin; i < end; ++i) {
    const Eigen::Vector3d xi = x[i];
    // (Within the region's bounds, and then, for a region of several boxes, within one of them.)
    bool in_region = inside(xi, rule.lo, rule.hi);
    if (in_region && n_regions > 1) in_region = insideAny(xi, regions, n_regions);
    bool asleep = false;
    if (rest && in_region) {
      for (std::size_t b = 0; b < n_boxes; ++b)
        if (rest[i] != 0 && inside(xi, boxes[b].min(), boxes[b].max()) && zones[b]->contains(to_body[b] * xi))
          rest[i] = 0;
      asleep = rest[i] >= rule.asleep_after;
    }
    const std::uint8_t a = in_region & !asleep;
    act[i] = a;
    active += a;
    sleeping += asleep;
    lo = lo.min(xi.array());
    hi = hi.max(xi.array());
  }
  RestingSlabs::Record r;
  r.active = active;
  r.sleeping = sleeping;
  r.bounds = Eigen::AlignedBox3d(lo.matrix(), hi.matrix());
  r.side = RestingSlabs::sideOf(r.bounds, rule.regions);
  return r;
}

void DemSystem::markEveryActive(const ActiveRule& rule) {
  const std::size_t n = state_.particles.size();
  std::size_t count = 0, sleeping = 0;
  // Every particle costs this loop the same: it is split evenly by count.
  const int team = teamSize(n);
#pragma omp parallel num_threads(team) reduction(+ : count, sleeping) if (team > 1)
  {
    const std::size_t t = std::size_t(omp_get_thread_num()), m = std::size_t(omp_get_num_threads());
    const RestingSlabs::Record r = markChunk(rule, n * t / m, n * (t + 1) / m);
    count += r.active;
    sleeping += r.sleeping;
  }
  active_count_ = count;
  sleeping_count_ = sleeping;
}

void DemSystem::rebuildNeighbors(const std::vector<std::uint8_t>* keep) {
  pair_live_.clear();     // the entries change: made again from the springs
  resting_.invalidate();  // the slabs hold other spheres
  DemState& s = state_;
  Particles& p = s.particles;
  const std::size_t n = p.size();
  // Springs of the old list, keyed by particle identity (stable under re-sorting).
  struct Spring {
    std::uint32_t a, b;
    Eigen::Vector3d shear, rolling;
  };
  const bool has_rolling = s.pair_rolling.size() == s.pair_shear.size() && !s.pair_rolling.empty();
  std::vector<Spring> springs;
  // The rows the old list has (particles added since it was built have none).
  const std::size_t old_rows =
      s.pair_shear.size() == s.neighbors.pairCount() && !s.neighbors.offsets().empty()
          ? std::min(n, s.neighbors.offsets().size() - 1)
          : 0;
  for (std::size_t i = 0; i < old_rows && !s.pair_shear.empty(); ++i)
    for (int k = s.neighbors.begin(i); k < s.neighbors.begin(i + 1); ++k) {
      const Eigen::Vector3d rolling = has_rolling ? s.pair_rolling[k] : Eigen::Vector3d::Zero();
      const std::size_t j = std::size_t(s.neighbors.neighbor(k));
      if (j < n && (s.pair_shear[k].squaredNorm() > 0.0 || rolling.squaredNorm() > 0.0))
        springs.push_back({p.id[i], p.id[j], s.pair_shear[k], rolling});
    }
  // Re-sort in cell order, then build the new list on the sorted particles, on a grid over the
  // particles' bounds (within the domain: a stray particle must not blow the grid up).
  Eigen::Vector3d lo = config_.domain_hi, hi = config_.domain_lo;
  for (const auto& x : p.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  lo = lo.cwiseMax(config_.domain_lo);
  hi = hi.cwiseMin(config_.domain_hi).cwiseMax(lo);
  std::vector<int> order = s.neighbors.cellOrder(p, lo, hi);
  if (keep)
    order.erase(std::remove_if(order.begin(), order.end(), [&](int i) { return !(*keep)[i]; }), order.end());
  p.permute(order);
  s.surface_history.permute(order);
  if (rest_steps_.size() == n) {
    std::vector<std::uint32_t> rest(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) rest[k] = rest_steps_[std::size_t(order[k])];
    rest_steps_.swap(rest);
  } else {
    rest_steps_.clear();
  }
  s.neighbors.build(p, lo, hi);
  resortSurfaceLists(order, n);
  s.pair_shear.assign(s.neighbors.pairCount(), Eigen::Vector3d::Zero());
  if (has_rolling) s.pair_rolling.assign(s.neighbors.pairCount(), Eigen::Vector3d::Zero());
  if (springs.empty()) return;
  const std::size_t kept = p.size();  // fewer than n when particles were dropped
  std::uint32_t max_id = 0;
  for (const Spring& sp : springs) max_id = std::max({max_id, sp.a, sp.b});
  for (auto id : p.id) max_id = std::max(max_id, id);
  std::vector<int> index_of(std::size_t(max_id) + 1, -1);
  for (std::size_t i = 0; i < kept; ++i) index_of[p.id[i]] = int(i);
  springs.erase(std::remove_if(springs.begin(), springs.end(),
                               [&](const Spring& sp) { return index_of[sp.a] < 0 || index_of[sp.b] < 0; }),
                springs.end());  // the contacts of dropped particles go with them
  // Each spring into its pair's entry of the new list (rows are sorted: a binary search; every
  // pair is listed once, so no two springs write one entry).
  const std::vector<int>& rows = s.neighbors.offsets();
  const std::vector<int>& cols = s.neighbors.neighborArray();
#pragma omp parallel for schedule(static) if (springs.size() > 4096)
  for (std::size_t q = 0; q < springs.size(); ++q) {
    const Spring& sp = springs[q];
    const int ia = index_of[sp.a], ib = index_of[sp.b];
    const int first = std::min(ia, ib), second = std::max(ia, ib);
    const auto row_begin = cols.begin() + rows[std::size_t(first)],
               row_end = cols.begin() + rows[std::size_t(first) + 1];
    const auto it = std::lower_bound(row_begin, row_end, second);
    if (it == row_end || *it != second) continue;  // the pair is no longer listed: its spring goes
    const std::size_t k = std::size_t(it - cols.begin());
    // Both springs are those of the pair's second body relative to its first: they change sign when
    // the pair's order flips.
    s.pair_shear[k] = ia > ib ? Eigen::Vector3d(-sp.shear) : sp.shear;
    if (has_rolling) s.pair_rolling[k] = ia > ib ? Eigen::Vector3d(-sp.rolling) : sp.rolling;
  }
}

void DemSystem::clearSurfaceLists() {
  ++surf_generation_;
  for (auto& list : surf_lists_) list.clear();
  surf_synced_.assign(surf_synced_.size(), 0);
  surf_ref_.clear();
}

void DemSystem::rebuildSurfaceLists() {
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  surf_lists_.resize(surfaces_.size());
  surf_synced_.resize(surfaces_.size(), 0);
  std::vector<std::size_t> todo;
  for (std::size_t si = 0; si < surfaces_.size(); ++si)
    if (!surf_lists_[si].valid(n) ||
        surfaces_[si].surface->displacementSince(surf_lists_[si].builtPose()) > 0.5 * config_.skin_m)
      todo.push_back(si);
  // Made between re-sorts: each reach grows by how far the particle already is from where the pair
  // list was built (it may stray another half skin, in any direction, before the next re-sort).
  const std::vector<Eigen::Vector3d>& built_at = state_.neighbors.builtAt();
  for (std::size_t si : todo)
    surf_lists_[si].build(*surfaces_[si].surface, p, config_.skin_m, nullptr, &built_at);
  if (!todo.empty()) ++surf_generation_;
  if (!todo.empty() && todo.size() == surfaces_.size()) {
    surf_ref_ = p.position;  // every list made here and now
    surf_synced_.assign(surfaces_.size(), 1);
  } else {
    for (std::size_t si : todo) surf_synced_[si] = 0;  // made at other positions than the rest
  }
}

void DemSystem::resortSurfaceLists(const std::vector<int>& order, std::size_t n_old) {
  ++surf_generation_;
  const Particles& p = state_.particles;
  const std::size_t n = p.size();
  surf_lists_.resize(surfaces_.size());
  surf_synced_.resize(surfaces_.size(), 0);
  // A particle keeps its entries of a fixed surface when it has not moved half the skin since they were
  // made (at surf_ref_): until the next re-sort it moves at most another half skin, so whatever it can
  // touch is within radius + skin of where they were made. The others are searched again.
  const bool have_ref = surf_ref_.size() == n_old;
  std::vector<std::uint8_t> keep(n, 0);
  if (have_ref) {
    std::vector<Eigen::Vector3d> ref(n);
    for (std::size_t k = 0; k < n; ++k) ref[k] = surf_ref_[std::size_t(order[k])];
    surf_ref_.swap(ref);
    const double limit2 = 0.25 * config_.skin_m * config_.skin_m;
    for (std::size_t k = 0; k < n; ++k) keep[k] = (p.position[k] - surf_ref_[k]).squaredNorm() <= limit2;
  }
  std::vector<std::uint8_t> carried(surfaces_.size(), 0);
  bool any_carried = false;
  for (std::size_t si = 0; si < surfaces_.size(); ++si) {
    const MeshSurface& m = *surfaces_[si].surface;
    SurfaceNeighborList previous = std::move(surf_lists_[si]);
    surf_lists_[si] = SurfaceNeighborList();
    const SurfaceNeighborList::Carry carry{previous, order, keep};
    // Only lists whose every entry was made at surf_ref_, of a surface that has not moved since.
    const bool can =
        have_ref && surf_synced_[si] && previous.valid(n_old) && SurfaceNeighborList::canCarry(m, carry);
    surf_lists_[si].build(m, p, config_.skin_m, can ? &carry : nullptr);
    carried[si] = can;
    any_carried = any_carried || can;
  }
  if (!any_carried) {
    surf_ref_ = p.position;
    surf_synced_.assign(surfaces_.size(), 1);
    return;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k]) surf_ref_[k] = p.position[k];
  surf_synced_ = carried;  // the lists made afresh here hold entries made at other positions
}

}  // namespace core
}  // namespace fedem_terramechanics
