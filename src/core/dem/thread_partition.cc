#include "fedem_terramechanics/core/dem/thread_partition.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

void ThreadPartition::balance(const std::vector<double>& weights, const std::vector<int>& slab_begin,
                              int parts) {
  const std::size_t slabs = weights.size();
  if (parts < 1 || slab_begin.size() != slabs + 1)
    throw Error("ThreadPartition::balance: " + std::to_string(parts) + " parts, " +
                std::to_string(slab_begin.size()) + " slab starts for " + std::to_string(slabs) + " slabs");
  if (factors_.size() != slabs) factors_.assign(slabs, 1.0);
  used_.resize(slabs);
  double total = 0.0;
  for (std::size_t s = 0; s < slabs; ++s) total += used_[s] = std::max(weights[s], 0.0) * factors_[s];
  // Unweighted (nothing to go by): every slab counts one.
  const auto weight = [&](std::size_t s) { return total > 0.0 ? used_[s] : 1.0; };
  const double sum = total > 0.0 ? total : double(slabs);
  slab_bounds_.assign(std::size_t(parts) + 1, int(slabs));
  slab_bounds_[0] = 0;
  // Part t takes the slabs whose middle lies before (t + 1) / parts of the running weight.
  double running = 0.0;
  std::size_t s = 0;
  for (int t = 0; t + 1 < parts; ++t) {
    const double target = sum * double(t + 1) / double(parts);
    while (s < slabs && running + 0.5 * weight(s) < target) running += weight(s++);
    slab_bounds_[std::size_t(t) + 1] = int(s);
  }
  particle_bounds_.resize(std::size_t(parts) + 1);
  for (int t = 0; t <= parts; ++t)
    particle_bounds_[std::size_t(t)] = std::size_t(slab_begin[std::size_t(slab_bounds_[std::size_t(t)])]);
}

void ThreadPartition::learn(const std::vector<double>& seconds) {
  const int n = parts();
  if (used_.empty() || n < 2 || seconds.size() != std::size_t(n)) return;
  std::vector<double>& weight = part_weight_;
  weight.assign(std::size_t(n), 0.0);
  double total_weight = 0.0, total_seconds = 0.0;
  for (int t = 0; t < n; ++t) {
    for (int s = slabBegin(t); s < slabBegin(t + 1); ++s) weight[std::size_t(t)] += used_[std::size_t(s)];
    if (!(weight[std::size_t(t)] > 0.0) || !(seconds[std::size_t(t)] > 0.0) ||
        !std::isfinite(seconds[std::size_t(t)]))
      return;
    total_weight += weight[std::size_t(t)];
    total_seconds += seconds[std::size_t(t)];
  }
  const double mean_rate = total_seconds / total_weight;
  for (int t = 0; t < n; ++t) {
    const double relative = seconds[std::size_t(t)] / weight[std::size_t(t)] / mean_rate;
    for (int s = slabBegin(t); s < slabBegin(t + 1); ++s) {
      double& f = factors_[std::size_t(s)];
      f = std::clamp(f * (1.0 + 0.5 * (relative - 1.0)), 0.125, 8.0);
    }
  }
}

void ThreadPartition::even(std::size_t n, int parts) {
  if (parts < 1) throw Error("ThreadPartition::even: " + std::to_string(parts) + " parts");
  used_.clear();
  slab_bounds_.assign(std::size_t(parts) + 1, 0);
  particle_bounds_.resize(std::size_t(parts) + 1);
  for (int t = 0; t <= parts; ++t) particle_bounds_[std::size_t(t)] = n * std::size_t(t) / std::size_t(parts);
}

}  // namespace core
}  // namespace fedem_terramechanics
