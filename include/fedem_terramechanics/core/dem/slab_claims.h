// Hands out the slabs of one phase of a step (the even slabs' pairs, the odd slabs', the surfaces),
// each exactly once, to whichever thread claims it first. A thread works through its own share
// (thread_partition.h) from the front and then takes what is left of the others' from their back:
// a thread that finishes early, or whose partner the VM has paused, does the rest instead of waiting
// at the phase's barrier, and only the slabs it takes over leave the other core's cache.
//
// A claim is an atomic exchange of the phase's token into the slab's flag: the first thread to
// exchange sees a different token, the others see their own. Tokens are 64-bit and never reused, so
// the flags need no resetting between phases (a 32-bit one would wrap after about 1.4e9 steps).
#pragma once

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "fedem_terramechanics/core/dem/thread_partition.h"

namespace fedem_terramechanics {
namespace core {

class SlabClaims {
 public:
  /// Room for `slabs` slabs; not while a phase is handed out.
  void resize(int slabs) {
    if (slabs <= size_) return;
    flags_.reset(new std::atomic<std::uint64_t>[std::size_t(slabs)]);
    for (int s = 0; s < slabs; ++s) flags_[std::size_t(s)].store(0, std::memory_order_relaxed);
    size_ = slabs;
  }
  /// A token for the next phase (called by one thread, before the phase).
  std::uint64_t newPhase() { return ++token_; }
  /// True for the first caller in the phase of `token` to claim slab s.
  bool claim(int s, std::uint64_t token) {
    return flags_[std::size_t(s)].exchange(token, std::memory_order_relaxed) != token;
  }

 private:
  std::unique_ptr<std::atomic<std::uint64_t>[]> flags_;
  int size_ = 0;
  std::uint64_t token_ = 0;
};

/// Inside a parallel region (or outside one, as a team of one): work(s) for every slab s of
/// `parity` (0 or 1; -1: every slab), each once: this thread's shares of `part` front to back, then
/// what is left of the others' back to front. The seconds each part's slabs took, whoever worked
/// them, are added to seconds[w * parts + t] (t the part, w this thread: a row per thread, sized by
/// the caller); the clock is read once per share and once per slab taken over (each read costs some
/// 20 ns, a slab some microseconds).
template <class Work>
void forEachClaimedSlab(const ThreadPartition& part, int parity, SlabClaims& claims, std::uint64_t token,
                        std::vector<double>& seconds, Work&& work) {
  using Clock = std::chrono::steady_clock;
  const int me = omp_get_thread_num(), team = omp_get_num_threads(), parts = part.parts();
  double* const row = seconds.data() + std::size_t(me) * std::size_t(parts);
  const auto mine = [&](int s) { return parity < 0 || (s & 1) == parity; };
  const auto since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  for (int t = me; t < parts; t += team) {
    const auto t0 = Clock::now();
    for (int s = part.slabBegin(t); s < part.slabBegin(t + 1); ++s)
      if (mine(s) && claims.claim(s, token)) work(s);
    row[t] += since(t0);
  }
  // (A slab already taken means its owner, working forward, got this far: the rest is taken too.)
  for (int k = 1; k < parts; ++k) {
    const int t = (me + k) % parts;
    for (int s = part.slabBegin(t + 1) - 1; s >= part.slabBegin(t); --s) {
      if (!mine(s)) continue;
      if (!claims.claim(s, token)) break;
      const auto t0 = Clock::now();
      work(s);
      row[t] += since(t0);
    }
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
