#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "fedem_terramechanics/core/dem/thread_partition.h"
#include "fedem_terramechanics/core/error.h"

using namespace fedem_terramechanics::core;

namespace {
// Slab starts for slabs of the given particle counts.
std::vector<int> starts(const std::vector<int>& counts) {
  std::vector<int> s(counts.size() + 1, 0);
  std::partial_sum(counts.begin(), counts.end(), s.begin() + 1);
  return s;
}

// The parts cover the slabs and the particles in order, without gaps.
void expectCovering(const ThreadPartition& p, int slabs, const std::vector<int>& slab_begin) {
  ASSERT_EQ(p.slabBegin(0), 0);
  ASSERT_EQ(p.slabBegin(p.parts()), slabs);
  for (int t = 0; t <= p.parts(); ++t) {
    if (t > 0) {
      EXPECT_LE(p.slabBegin(t - 1), p.slabBegin(t));
    }
    EXPECT_EQ(p.particleBegin(t), std::size_t(slab_begin[std::size_t(p.slabBegin(t))]));
  }
  EXPECT_EQ(p.particleCount(), std::size_t(slab_begin.back()));
}

double share(const ThreadPartition& p, const std::vector<double>& w, int t) {
  return std::accumulate(w.begin() + p.slabBegin(t), w.begin() + p.slabBegin(t + 1), 0.0);
}
}  // namespace

TEST(ThreadPartition, EvenWorkSplitsInHalves) {
  const std::vector<double> w(10, 3.0);
  const auto begin = starts(std::vector<int>(10, 7));
  ThreadPartition p;
  p.balance(w, begin, 2);
  expectCovering(p, 10, begin);
  EXPECT_EQ(p.slabBegin(1), 5);
  EXPECT_EQ(p.particleBegin(1), 35u);
}

TEST(ThreadPartition, ConcentratedWorkIsSharedNotSplitBySlabCount) {
  // An active region over slabs 40-59 of 100: the other slabs weigh almost nothing.
  std::vector<double> w(100, 0.01);
  for (int s = 40; s < 60; ++s) w[std::size_t(s)] = 10.0;
  const auto begin = starts(std::vector<int>(100, 50));
  ThreadPartition p;
  p.balance(w, begin, 2);
  expectCovering(p, 100, begin);
  EXPECT_EQ(p.slabBegin(1), 50);
  // Four parts: each within one slab's weight of a quarter.
  p.balance(w, begin, 4);
  expectCovering(p, 100, begin);
  const double total = std::accumulate(w.begin(), w.end(), 0.0);
  for (int t = 0; t < 4; ++t) EXPECT_NEAR(share(p, w, t), total / 4, 10.0) << "part " << t;
}

TEST(ThreadPartition, UnevenSlabsAndMorePartsThanSlabs) {
  const std::vector<double> w{10, 0, 0, 0, 10};
  const auto begin = starts({5, 0, 3, 0, 9});
  ThreadPartition p;
  p.balance(w, begin, 2);
  expectCovering(p, 5, begin);
  EXPECT_DOUBLE_EQ(share(p, w, 0), 10.0);
  p.balance(w, begin, 8);  // some parts get nothing, all slabs are still handed out once
  expectCovering(p, 5, begin);
  double sum = 0.0;
  for (int t = 0; t < 8; ++t) sum += share(p, w, t);
  EXPECT_DOUBLE_EQ(sum, 20.0);
}

TEST(ThreadPartition, NoWorkSplitsBySlabCount) {
  const auto begin = starts(std::vector<int>(6, 4));
  ThreadPartition p;
  p.balance(std::vector<double>(6, 0.0), begin, 3);
  expectCovering(p, 6, begin);
  EXPECT_EQ(p.slabBegin(1), 2);
  EXPECT_EQ(p.slabBegin(2), 4);
}

TEST(ThreadPartition, EvenSplitAndBlocks) {
  ThreadPartition p;
  p.even(10, 3);
  ASSERT_EQ(p.parts(), 3);
  EXPECT_EQ(p.particleBegin(0), 0u);
  EXPECT_EQ(p.particleBegin(1), 3u);
  EXPECT_EQ(p.particleBegin(2), 6u);
  EXPECT_EQ(p.particleBegin(3), 10u);
  // Blocks of 4 start at particles 0, 4, 8: in parts [0, 3), [3, 6) and [6, 10), one block each.
  EXPECT_EQ(p.blockBegin(0, 4), 0u);
  EXPECT_EQ(p.blockBegin(1, 4), 1u);
  EXPECT_EQ(p.blockBegin(2, 4), 2u);
  EXPECT_EQ(p.blockBegin(3, 4), 3u);
}

TEST(ThreadPartition, BadInputIsRefused) {
  ThreadPartition p;
  EXPECT_THROW(p.balance({1.0, 1.0}, {0, 1, 2}, 0), Error);
  EXPECT_THROW(p.balance({1.0, 1.0}, {0, 1}, 2), Error);
  EXPECT_THROW(p.even(5, 0), Error);
}

TEST(ThreadPartition, LearnsFromTheTimesThePartsTook) {
  const std::vector<double> w(10, 1.0);
  const auto begin = starts(std::vector<int>(10, 5));
  ThreadPartition p;
  p.balance(w, begin, 2);
  ASSERT_EQ(p.slabBegin(1), 5);
  // Part 0 took twice as long for the same weight: its cost per unit is 4/3 of the mean, part 1's
  // 2/3, and the factors move half way: 7/6 and 5/6.
  p.learn({2.0, 1.0});
  EXPECT_DOUBLE_EQ(p.factor(0), 7.0 / 6.0);
  EXPECT_DOUBLE_EQ(p.factor(9), 5.0 / 6.0);
  p.balance(w, begin, 2);
  expectCovering(p, 10, begin);
  EXPECT_EQ(p.slabBegin(1), 4);  // the slow part gives a slab away
  // Equal times for the weights they had: nothing moves.
  // (Part 0: slabs 0-3 at 7/6; part 1: slab 4 at 7/6 and slabs 5-9 at 5/6.)
  p.learn({4.0 * 7.0 / 6.0, 7.0 / 6.0 + 5.0 * 5.0 / 6.0});
  EXPECT_NEAR(p.factor(0), 7.0 / 6.0, 1e-12);
  EXPECT_NEAR(p.factor(9), 5.0 / 6.0, 1e-12);
}

TEST(ThreadPartition, LearnsNothingFromWhatItCannotUse) {
  const std::vector<double> w(6, 1.0);
  const auto begin = starts(std::vector<int>(6, 3));
  ThreadPartition p;
  p.balance(w, begin, 2);
  p.learn({1.0});                // a count that is not the parts'
  p.learn({1.0, 0.0});           // a part that took no time
  p.learn({1.0, std::nan("")});  // or no number
  for (int s = 0; s < 6; ++s) EXPECT_EQ(p.factor(s), 1.0);
  // Far slower parts move the factors no further than 8 (and 1/8).
  for (int k = 0; k < 50; ++k) p.learn({1e6, 1.0});
  EXPECT_EQ(p.factor(0), 8.0);
  EXPECT_EQ(p.factor(5), 0.125);
  // A split by particle count has no slabs to learn for: the factors stay as they were.
  p.even(18, 2);
  p.learn({1.0, 2.0});
  p.balance(w, begin, 2);
  EXPECT_EQ(p.factor(0), 8.0);
  EXPECT_EQ(p.factor(5), 0.125);
  // A new slab count starts again at 1.
  p.balance(std::vector<double>(4, 1.0), starts(std::vector<int>(4, 3)), 2);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(p.factor(s), 1.0);
}
