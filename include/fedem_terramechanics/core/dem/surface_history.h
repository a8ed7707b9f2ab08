// Tangential-spring history of sphere-surface contacts. Keyed by the sphere and matched by contact
// point, not by triangle, so a contact sliding from one triangle onto the next keeps its spring.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/state_container.h"

namespace fedem_terramechanics {
namespace core {

struct SurfaceContactState {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< last contact point, world [m]
  Eigen::Vector3d shear_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rolling_nm = Eigen::Vector3d::Zero();  ///< elastic-plastic rolling spring [N m]
  int surface = -1;
  // Written to state files as it lies in memory: the four bytes after `surface` are named and zero,
  // so that a file holds no uninitialised padding (two runs in the same state write the same bytes).
  std::int32_t reserved = 0;
};
static_assert(sizeof(SurfaceContactState) == 3 * sizeof(Eigen::Vector3d) + 8,
              "SurfaceContactState: state files store it as it lies in memory");

class SurfaceHistory {
 public:
  void resize(std::size_t owners) { previous_.assign(owners, {}); }
  std::size_t size() const { return previous_.size(); }
  void clear() {
    for (auto& v : previous_) v.clear();
  }
  /// Spring of the previous contact of `owner` with `surface` nearest to `point` (within `match_m`),
  /// or zero for a new contact.
  Eigen::Vector3d recall(std::size_t owner, int surface, const Eigen::Vector3d& point, double match_m) const {
    return recallState(owner, surface, point, match_m).shear_m;
  }
  /// The same for the whole history of the contact (springs zero for a new contact).
  SurfaceContactState recallState(std::size_t owner, int surface, const Eigen::Vector3d& point,
                                  double match_m) const {
    double best = match_m * match_m;
    SurfaceContactState found;
    for (const auto& c : previous_[owner]) {
      if (c.surface != surface) continue;
      const double d2 = (c.point - point).squaredNorm();
      if (d2 < best) {
        best = d2;
        found = c;
      }
    }
    return found;
  }
  /// The one contact `owner` has stored, when it has exactly one (else null), for a caller whose
  /// owner has one contact this step too: recallSole and an update in place then give what recallState,
  /// the update and store would, without the copies.
  SurfaceContactState* sole(std::size_t owner) {
    std::vector<SurfaceContactState>& v = previous_[owner];
    return v.size() == 1 ? v.data() : nullptr;
  }
  /// Makes the sole stored contact what recallState(owner, surface, point, match_m) would return:
  /// kept when it matches (the same surface, its point within match_m), else a new contact.
  static void recallSole(SurfaceContactState& sole, int surface, const Eigen::Vector3d& point,
                         double match_m) {
    if (!(sole.surface == surface && (sole.point - point).squaredNorm() < match_m * match_m))
      sole = SurfaceContactState{};
  }
  /// Replaces the contacts of `owner` by those of this step (contacts not listed have opened). A copy
  /// into the owner's own buffer, which keeps its capacity: after the first steps nothing is allocated
  /// (swapping buffers instead passed them from owner to owner, and with threads from the memory one
  /// thread had allocated to another).
  void store(std::size_t owner, const std::vector<SurfaceContactState>& current) {
    previous_[owner].assign(current.begin(), current.end());
  }
  const std::vector<SurfaceContactState>& contacts(std::size_t owner) const { return previous_[owner]; }
  /// Follows a reordering of the owners: new owner k is old owner order[k].
  void permute(const std::vector<int>& order) {
    std::vector<std::vector<SurfaceContactState>> out(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k].swap(previous_[order[k]]);
    previous_.swap(out);
  }
  std::size_t bytes() const {
    std::size_t b = previous_.capacity() * sizeof(previous_[0]);
    for (const auto& v : previous_) b += v.capacity() * sizeof(SurfaceContactState);
    return b;
  }

 private:
  std::vector<std::vector<SurfaceContactState>> previous_;
};

/// The springs into a state file's payload, one list per owner (a particle, a probe); defined with
/// the DEM state file (dem_state_file.cc).
void writeSurfaceHistory(ByteWriter& w, const SurfaceHistory& history);
/// What writeSurfaceHistory wrote, for `owners` owners (or none), each called `owner` in messages.
SurfaceHistory readSurfaceHistory(ByteReader& r, std::size_t owners, const std::string& owner);

}  // namespace core
}  // namespace fedem_terramechanics
