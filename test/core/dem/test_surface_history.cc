// SurfaceHistory's in-place path (sole + recallSole) against recallState, the path it stands in for.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "fedem_terramechanics/core/dem/surface_history.h"

namespace fc = fedem_terramechanics::core;

namespace {

fc::SurfaceContactState contactAt(const Eigen::Vector3d& point, int surface) {
  fc::SurfaceContactState c;
  c.point = point;
  c.surface = surface;
  c.shear_m = Eigen::Vector3d(1e-6, -2e-6, 3e-7);
  c.rolling_nm = Eigen::Vector3d(0.0, 4e-5, 0.0);
  return c;
}

bool sameBytes(const fc::SurfaceContactState& a, const fc::SurfaceContactState& b) {
  return std::memcmp(&a, &b, sizeof(a)) == 0;
}

}  // namespace

TEST(SurfaceHistory, SoleIsTheOneStoredContactOnly) {
  fc::SurfaceHistory h;
  h.resize(3);
  h.store(1, {contactAt(Eigen::Vector3d(0.1, 0.0, 0.0), 0)});
  h.store(2, {contactAt(Eigen::Vector3d(0.1, 0.0, 0.0), 0), contactAt(Eigen::Vector3d(0.2, 0.0, 0.0), 1)});
  EXPECT_EQ(h.sole(0), nullptr);  // none stored
  ASSERT_NE(h.sole(1), nullptr);
  EXPECT_TRUE(sameBytes(*h.sole(1), h.contacts(1)[0]));
  EXPECT_EQ(h.sole(2), nullptr);  // two stored
}

TEST(SurfaceHistory, RecallSoleGivesWhatRecallStateGives) {
  const Eigen::Vector3d stored_at(0.1, 0.2, 0.3);
  const double match = 0.003;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    Eigen::Vector3d point;
    int surface;
  };
  const Case cases[] = {
      {stored_at, 0},                                      // the same point
      {stored_at + Eigen::Vector3d(0.002, 0.0, 0.0), 0},   // moved, within the match distance
      {stored_at + Eigen::Vector3d(0.0, 0.0, 0.0031), 0},  // moved beyond it: a new contact
      {stored_at + Eigen::Vector3d(0.0, match, 0.0), 0},   // at the match distance (recallState decides)
      {stored_at, 1},                                      // another surface: a new contact
      {Eigen::Vector3d(nan, 0.0, 0.0), 0},                 // a NaN point matches nothing
  };
  for (const Case& c : cases) {
    fc::SurfaceHistory h;
    h.resize(1);
    h.store(0, {contactAt(stored_at, 0)});
    const fc::SurfaceContactState expected = h.recallState(0, c.surface, c.point, match);
    fc::SurfaceContactState* sole = h.sole(0);
    ASSERT_NE(sole, nullptr);
    fc::SurfaceHistory::recallSole(*sole, c.surface, c.point, match);
    EXPECT_TRUE(sameBytes(*sole, expected)) << "point " << c.point.transpose() << " surface " << c.surface;
  }
}
