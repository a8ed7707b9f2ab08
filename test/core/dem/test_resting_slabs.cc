// RestingSlabs: which chunks of spheres an evaluation of the active flags looks at, and which spheres
// the half kicks may pass over.
#include <gtest/gtest.h>

#include "fedem_terramechanics/core/dem/resting_slabs.h"

using namespace fedem_terramechanics::core;

namespace {
const Eigen::Vector3d kInfinity = Eigen::Vector3d::Constant(INFINITY);

// The region [lo, hi], as one box.
std::vector<Eigen::AlignedBox3d> region(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return {Eigen::AlignedBox3d(lo, hi)};
}

// Evaluates every chunk of slabs `starts` as a sweep along x would find them: chunk c has centres in
// [c, c + 1] x [0, 1] x [0, 1] and `active(c)` active spheres.
template <class Active>
void evaluate(RestingSlabs& r, const std::vector<int>& starts, const Eigen::Vector3d& lo,
              const Eigen::Vector3d& hi, Active active) {
  r.beginEvaluation(starts, region(lo, hi), {});
  for (int c = 0; c < r.chunks(); ++c) {
    RestingSlabs::Record rec;
    rec.active = active(c);
    rec.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(c, 0, 0), Eigen::Vector3d(c + 1, 1, 1));
    rec.side = RestingSlabs::sideOf(rec.bounds, region(lo, hi));
    r.record(c, rec);
  }
  std::size_t total = 0, sleeping = 0;
  r.endEvaluation(total, sleeping);
}
}  // namespace

TEST(RestingSlabs, SlabsAreCutIntoChunksAndAFirstEvaluationLooksAtEveryOne) {
  RestingSlabs r;
  // Slabs of 10, 150 and 0 spheres: chunks [0, 10), [10, 74), [74, 138), [138, 160).
  r.beginEvaluation({0, 10, 160, 160}, region(-kInfinity, kInfinity), {});
  ASSERT_EQ(r.chunks(), 4);
  EXPECT_EQ(r.chunkBegin(2), 74);
  EXPECT_EQ(r.chunkBegin(4), 160);
  for (int c = 0; c < 4; ++c) EXPECT_TRUE(r.lookAt(c)) << c;
}

TEST(RestingSlabs, OnlyChunksWhereAFlagCanChangeAreLookedAtAgain) {
  const std::vector<int> starts{0, 10, 20, 30};
  const Eigen::Vector3d lo(0.5, -INFINITY, -INFINITY), hi(1.5, INFINITY, INFINITY);
  RestingSlabs r;
  evaluate(r, starts, lo, hi, [](int c) { return c == 1 ? 4 : 0; });
  r.beginEvaluation(starts, region(lo, hi), {});  // nothing has moved
  EXPECT_FALSE(r.lookAt(0));
  EXPECT_TRUE(r.lookAt(1));  // it has active spheres
  EXPECT_FALSE(r.lookAt(2));
  // A wake box over chunk 2, a woken sphere in chunk 0.
  const Eigen::AlignedBox3d box(Eigen::Vector3d(2.5, 0.5, 0.5), Eigen::Vector3d(4, 2, 2));
  r.woken(7);
  r.beginEvaluation(starts, region(lo, hi), {box});
  EXPECT_TRUE(r.lookAt(2));
  EXPECT_TRUE(r.lookAt(0));
  std::size_t active = 0, sleeping = 0;
  r.endEvaluation(active, sleeping);
  EXPECT_EQ(active, 4u);
  EXPECT_EQ(r.slabActive(1), 4u);
  // A re-sort: other slabs, every chunk looked at.
  r.beginEvaluation({0, 15, 30}, region(lo, hi), {});
  EXPECT_TRUE(r.lookAt(0));
}

namespace {
// Three chunks of held spheres along x as evaluate() lays them out, the region x <= from; which of
// them are looked at once its edge has moved to x = to.
std::vector<bool> lookedAtAfterTheEdgeMoved(double from, double to) {
  const std::vector<int> starts{0, 10, 20, 30};
  RestingSlabs r;
  evaluate(r, starts, -kInfinity, Eigen::Vector3d(from, INFINITY, INFINITY), [](int) { return 0; });
  r.beginEvaluation(starts, region(-kInfinity, Eigen::Vector3d(to, INFINITY, INFINITY)), {});
  return {r.lookAt(0), r.lookAt(1), r.lookAt(2)};
}
}  // namespace

TEST(RestingSlabs, ARegionThatMovesIsFollowedWhereItsEdgeCrossesAChunk) {
  // From x = 2.2 (chunks 0 and 1 inside, 2 across the edge) to 2.3: chunk 2 only.
  EXPECT_EQ(lookedAtAfterTheEdgeMoved(2.2, 2.3), (std::vector<bool>{false, false, true}));
  // Back across chunk 1, to 1.5: chunk 1, and chunk 2, which is now wholly outside.
  EXPECT_EQ(lookedAtAfterTheEdgeMoved(2.2, 1.5), (std::vector<bool>{false, true, true}));
  // From 0.5 to 0.7, within chunk 0: chunks 1 and 2, wholly outside before and after, are not.
  EXPECT_EQ(lookedAtAfterTheEdgeMoved(0.5, 0.7), (std::vector<bool>{true, false, false}));
}

TEST(RestingSlabs, TheKicksPassOverOnlyHeldSpheresNoActiveOneTouches) {
  // Slabs of spheres [0, 30), [30, 60), [60, 160), [160, 190); one chunk each but slab 2's two.
  const std::vector<int> starts{0, 30, 60, 160, 190};
  RestingSlabs r;
  const auto with_last = [&](std::uint32_t active) {
    evaluate(r, starts, -kInfinity, kInfinity, [&](int c) { return c == 4 ? active : 0; });
  };
  std::vector<SphereRun> runs;
  const auto ranges = [&runs] {
    std::vector<std::size_t> out;
    for (const SphereRun& q : runs) out.insert(out.end(), {q.begin, q.end});
    return out;
  };
  with_last(7);
  r.firstKickFlagsTaken();
  r.restingRuns(runs);  // nothing is known at rest yet
  EXPECT_TRUE(runs.empty());
  with_last(7);  // the forces' flags
  EXPECT_TRUE(r.heldThroughout(0));
  EXPECT_FALSE(r.heldThroughout(3));
  r.forcesDone();  // slabs 0 and 1 at rest; 2 touches 3's active spheres
  with_last(7);    // the next step's first kick
  r.restingRuns(runs);
  EXPECT_EQ(ranges(), (std::vector<std::size_t>{0, 60}));
  r.invalidate();
  r.restingRuns(runs);
  EXPECT_TRUE(runs.empty());
  EXPECT_FALSE(r.heldThroughout(0));
  // Spheres that moved in the first kick and are held for the forces (they drifted out of the
  // region) get their second kick: it stops them.
  with_last(7);
  r.firstKickFlagsTaken();
  with_last(0);
  EXPECT_FALSE(r.heldThroughout(3));
  EXPECT_TRUE(r.heldThroughout(2));
}

TEST(RestingSlabs, AfterADriftOnlyActiveChunksNearAnEdgeAreLookedAt) {
  // Four chunks along x, all but chunk 1 with active spheres; the region [0, 3.5] in x, a wake box
  // over x in [1.2, 2.5]. After the spheres drifted by 0.1 at most, only the chunks that may have
  // crossed an edge are looked at again.
  const std::vector<int> starts{0, 10, 20, 30, 40};
  const Eigen::Vector3d lo(0, -INFINITY, -INFINITY), hi(3.5, INFINITY, INFINITY);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(1.2, -1, -1), Eigen::Vector3d(2.5, 2, 2));
  const Eigen::AlignedBox3d wide(Eigen::Vector3d(0.8, -1, -1), Eigen::Vector3d(2.5, 2, 2));
  RestingSlabs r;
  r.beginEvaluation(starts, region(lo, hi), {box});
  for (int c = 0; c < r.chunks(); ++c) {
    RestingSlabs::Record rec;
    rec.active = c == 1 ? 0 : 5;
    rec.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(0.2 + c, 0, 0), Eigen::Vector3d(0.8 + c, 1, 1));
    rec.side = RestingSlabs::sideOf(rec.bounds, region(lo, hi));
    r.record(c, rec);
  }
  std::size_t active = 0, sleeping = 0;
  r.endEvaluation(active, sleeping);
  // Chunk c spans x in [c + 0.2, c + 0.8]; reach 0.1 more. Chunk 1 holds no active sphere.
  r.beginEvaluation(starts, region(lo, hi), {box}, 0.1);
  EXPECT_FALSE(r.lookAt(0));  // inside the region, clear of the box
  EXPECT_FALSE(r.lookAt(1));  // nobody moved
  EXPECT_TRUE(r.lookAt(2));   // [2.1, 2.9] across the box's edge at 2.5
  EXPECT_TRUE(r.lookAt(3));   // [3.1, 3.9] across the region's at 3.5
  // Further, or with other boxes than the last evaluation's, it looks as without a drift.
  r.beginEvaluation(starts, region(lo, hi), {box}, 0.5);
  EXPECT_TRUE(r.lookAt(0));
  r.beginEvaluation(starts, region(lo, hi), {wide}, 0.1);
  EXPECT_TRUE(r.lookAt(0));
}

TEST(RestingSlabs, AfterADriftAChunkWhollyInsideAWakeBoxIsLookedAt) {
  // The wake zone's edge may lie anywhere inside its box: an active sphere there may have drifted
  // into the zone, where its sleep counter is reset.
  const std::vector<int> starts{0, 10, 20};
  const Eigen::Vector3d lo = Eigen::Vector3d::Constant(-INFINITY), hi = -lo;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1.5, 2, 2));
  RestingSlabs r;
  r.beginEvaluation(starts, region(lo, hi), {box});
  for (int c = 0; c < r.chunks(); ++c) {
    RestingSlabs::Record rec;
    rec.active = 5;
    rec.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(0.2 + 2 * c, 0, 0), Eigen::Vector3d(0.8 + 2 * c, 1, 1));
    rec.side = RestingSlabs::sideOf(rec.bounds, region(lo, hi));
    r.record(c, rec);
  }
  std::size_t active = 0, sleeping = 0;
  r.endEvaluation(active, sleeping);
  r.beginEvaluation(starts, region(lo, hi), {box}, 0.1);
  EXPECT_TRUE(r.lookAt(0));   // [0.1, 0.9]: inside the box
  EXPECT_FALSE(r.lookAt(1));  // [2.1, 2.9]: clear of it
}

TEST(RestingSlabs, AChunkIsInsideARegionOfSeveralBoxesWithinOneOfThem) {
  const Eigen::Vector3d lo(0, -INFINITY, -INFINITY), hi(2, INFINITY, INFINITY);
  const Eigen::Vector3d lo2(2, -INFINITY, -INFINITY), hi2(5, INFINITY, INFINITY);
  const std::vector<Eigen::AlignedBox3d> two{Eigen::AlignedBox3d(lo, hi), Eigen::AlignedBox3d(lo2, hi2)};
  const auto at = [](double a, double b) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(a, 0, 0), Eigen::Vector3d(b, 1, 1));
  };
  EXPECT_EQ(RestingSlabs::sideOf(at(0.5, 1.5), two), RestingSlabs::kInside);
  EXPECT_EQ(RestingSlabs::sideOf(at(3, 4), two), RestingSlabs::kInside);
  EXPECT_EQ(RestingSlabs::sideOf(at(1.5, 2.5), two), RestingSlabs::kAcross);  // in the union, in neither
  EXPECT_EQ(RestingSlabs::sideOf(at(4.5, 5.5), two), RestingSlabs::kAcross);
  EXPECT_EQ(RestingSlabs::sideOf(at(6, 7), two), RestingSlabs::kOutside);
  EXPECT_EQ(RestingSlabs::sideOf(at(6, 7), std::vector<Eigen::AlignedBox3d>{}), RestingSlabs::kOutside);
}

TEST(RestingSlabs, WhenOneBoxOfTheRegionMovesOnlyTheChunksItsEdgeCrossedAreLookedAt) {
  // Five chunks of held spheres, chunk c over x in [c, c + 1]; the region [0, 1.5] and [3.5, 5]; then
  // the second box grows to [2.5, 5]. Chunks 0 and 4 stay inside and are left alone; chunk 1 lies
  // across the first box's edge, chunk 2 was outside and chunk 3 across: all three are looked at.
  const std::vector<int> starts{0, 10, 20, 30, 40, 50};
  const auto box = [](double a, double b) {
    return Eigen::AlignedBox3d(Eigen::Vector3d(a, -INFINITY, -INFINITY),
                               Eigen::Vector3d(b, INFINITY, INFINITY));
  };
  const std::vector<Eigen::AlignedBox3d> before{box(0, 1.5), box(3.5, 5)}, after{box(0, 1.5), box(2.5, 5)};
  RestingSlabs r;
  r.beginEvaluation(starts, before, {});
  for (int c = 0; c < r.chunks(); ++c) {
    RestingSlabs::Record rec;
    rec.bounds = Eigen::AlignedBox3d(Eigen::Vector3d(c, 0, 0), Eigen::Vector3d(c + 1, 1, 1));
    rec.side = RestingSlabs::sideOf(rec.bounds, before);
    r.record(c, rec);
  }
  std::size_t active = 0, sleeping = 0;
  r.endEvaluation(active, sleeping);
  r.beginEvaluation(starts, before, {});
  for (int c = 0; c < 5; ++c) EXPECT_FALSE(r.lookAt(c)) << c;  // nothing moved
  r.beginEvaluation(starts, after, {});
  EXPECT_EQ((std::vector<bool>{r.lookAt(0), r.lookAt(1), r.lookAt(2), r.lookAt(3), r.lookAt(4)}),
            (std::vector<bool>{false, true, true, true, false}));
}
