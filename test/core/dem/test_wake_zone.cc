// The wake zone (wake_zone.h): every point within its reach of the surface, nothing much farther.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../mesh_distance.h"
#include "fedem_terramechanics/core/dem/wake_zone.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

using namespace fedem_terramechanics::core;

using test_support::distanceToMesh;

TEST(WakeZone, HoldsEveryPointWithinItsReachAndNoneFarBeyond) {
  const double reach = 0.057;
  const MeshSurface wheel("wheel", makeCylinderMesh(0.16, 0.15, 96, 4), 0);
  const WakeZone zone(wheel, reach);
  const double slack = std::sqrt(3.0) * zone.cellSize();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  int near = 0, far = 0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p(u(rng), 0.6 * u(rng), u(rng));
    const double d = distanceToMesh(wheel.mesh(), p);
    if (d <= reach) {
      ++near;
      ASSERT_TRUE(zone.contains(p)) << p.transpose() << " at " << d << " m";
    } else if (d > reach + slack) {
      ++far;
      ASSERT_FALSE(zone.contains(p)) << p.transpose() << " at " << d << " m";
    }
  }
  EXPECT_GT(near, 2000);  // both sides were tried
  EXPECT_GT(far, 2000);
  EXPECT_LE(slack, 0.3 * reach);
}

TEST(WakeZone, LeavesOutTheCornersOfAWheelsBox) {
  // Ahead of the rim at 45 degrees, a reach and a half out: inside the wheel's box grown by the
  // reach, and far from the wheel.
  const double r = 0.16, reach = 0.057;
  const MeshSurface wheel("wheel", makeCylinderMesh(r, 0.15, 96, 4), 0);
  const WakeZone zone(wheel, reach);
  const Eigen::Vector3d corner = (r + 1.5 * reach) * Eigen::Vector3d(M_SQRT1_2, 0.0, -M_SQRT1_2);
  EXPECT_LT(corner.cwiseAbs().maxCoeff(), r + reach);
  EXPECT_FALSE(zone.contains(corner));
  EXPECT_TRUE(zone.contains(Eigen::Vector3d(0.0, 0.0, -(r + 0.9 * reach))));  // below the rim
  EXPECT_TRUE(zone.contains(Eigen::Vector3d(r - 0.5 * reach, 0.0, 0.0)));     // just inside the rim
  EXPECT_FALSE(zone.contains(Eigen::Vector3d(0.0, 0.0, -(r + 2.0 * reach))));
  EXPECT_FALSE(zone.contains(Eigen::Vector3d(std::nan(""), 0.0, 0.0)));
}

TEST(WakeZone, AZeroReachHoldsTheSurfaceAndABadOneIsRefusedByName) {
  const MeshSurface plate("plate", makeRectangleMesh(-0.03, 0.03, -0.03, 0.03, 0.0, 4, 4), 0);
  const WakeZone zone(plate, 0.0);
  EXPECT_TRUE(zone.contains(Eigen::Vector3d(0.01, -0.02, 0.0)));
  EXPECT_FALSE(zone.contains(Eigen::Vector3d(0.01, -0.02, 0.01)));
  try {
    WakeZone bad(plate, -1.0);
    FAIL() << "a negative reach was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'plate'"), std::string::npos) << e.what();
  }
}
