#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <numeric>
#include <thread>
#include <vector>

#include "fedem_terramechanics/core/dem/slab_claims.h"
#include "fedem_terramechanics/core/dem/thread_partition.h"

using namespace fedem_terramechanics::core;

namespace {
// A partition of `slabs` slabs of 10 particles each into `parts` parts, by the given weights.
ThreadPartition partition(const std::vector<double>& weights, int parts) {
  std::vector<int> begin(weights.size() + 1, 0);
  for (std::size_t s = 0; s < weights.size(); ++s) begin[s + 1] = begin[s] + 10;
  ThreadPartition p;
  p.balance(weights, begin, parts);
  return p;
}
}  // namespace

TEST(SlabClaims, ATeamOfOneWorksEverySlabOfTheParityOnceInOrder) {
  const ThreadPartition part = partition(std::vector<double>(9, 1.0), 3);
  SlabClaims claims;
  claims.resize(9);
  std::vector<double> seconds(3 * 3, 0.0);  // a row per worker, a column per part
  for (int parity : {0, 1, -1}) {
    std::vector<int> seen;
    forEachClaimedSlab(part, parity, claims, claims.newPhase(), seconds, [&](int s) { seen.push_back(s); });
    std::vector<int> expected;
    for (int s = 0; s < 9; ++s)
      if (parity < 0 || s % 2 == parity) expected.push_back(s);
    EXPECT_EQ(seen, expected) << "parity " << parity;
  }
  // The one worker's row holds each part's time; the others' rows are untouched.
  for (int t = 0; t < 3; ++t) EXPECT_GT(seconds[std::size_t(t)], 0.0) << t;
  for (std::size_t k = 3; k < seconds.size(); ++k) EXPECT_EQ(seconds[k], 0.0) << k;
}

TEST(SlabClaims, EverySlabOnceWhateverTheThreadsDoAndWithoutResetting) {
  // Part 0 has nearly all slabs (each takes 0.2 ms, whoever works it): the other thread, done with
  // its own, takes over what is left of them, from the back. Over many phases (the flags are never
  // reset) each slab is worked once.
  const int slabs = 24;
  std::vector<double> w(slabs, 1.0);
  w[slabs - 1] = 100.0;  // part 1: the last slab alone
  const ThreadPartition part = partition(w, 2);
  ASSERT_EQ(part.slabBegin(1), slabs - 1);
  SlabClaims claims;
  claims.resize(slabs);
  std::vector<double> seconds(2 * 2, 0.0);
  int stolen = 0, team = 1;
  for (int phase = 0; phase < 20; ++phase) {
    std::vector<std::atomic<int>> count(slabs);
    std::vector<int> by(slabs, -1);
    const std::uint64_t token = claims.newPhase();
    const int parity = phase % 3 - 1;
#pragma omp parallel num_threads(2)
    forEachClaimedSlab(part, parity, claims, token, seconds, [&](int s) {
      count[std::size_t(s)].fetch_add(1);
      by[std::size_t(s)] = omp_get_thread_num();
      if (omp_get_thread_num() == 1) team = 2;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
    for (int s = 0; s < slabs; ++s) {
      const bool wanted = parity < 0 || s % 2 == parity;
      EXPECT_EQ(count[std::size_t(s)].load(), wanted ? 1 : 0) << "phase " << phase << " slab " << s;
      if (wanted && s < part.slabBegin(1) && by[std::size_t(s)] != 0) ++stolen;
    }
  }
  // (Only where the runtime gave the team two threads can anything be taken over.) What the second
  // thread took over of part 0 counts as part 0's time: 311 of its slabs against 13 of part 1's.
  if (team > 1) {
    EXPECT_GT(stolen, 0);
    EXPECT_GT(seconds[2 * 1 + 0], 0.0);
  }
  EXPECT_GT(seconds[0] + seconds[2], 150 * 200e-6);
  EXPECT_LT(seconds[1] + seconds[3], 0.2 * (seconds[0] + seconds[2]));
}

TEST(SlabClaims, GrowsBetweenPhasesAndNeverReusesAToken) {
  SlabClaims claims;
  claims.resize(4);
  const std::uint64_t token = claims.newPhase();
  EXPECT_TRUE(claims.claim(3, token));
  EXPECT_FALSE(claims.claim(3, token));
  claims.resize(2);  // (smaller: kept as it is)
  EXPECT_FALSE(claims.claim(3, token));
  claims.resize(8);  // (between phases) a new phase's token is new to every slab
  const std::uint64_t next = claims.newPhase();
  EXPECT_NE(next, token);
  for (int s = 0; s < 8; ++s) EXPECT_TRUE(claims.claim(s, next));
}
