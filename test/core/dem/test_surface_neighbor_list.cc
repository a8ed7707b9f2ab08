// The per-surface contact lists against a brute-force search over every triangle.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>

#include "fedem_terramechanics/core/dem/dem_system.h"
#include "fedem_terramechanics/core/dem/surface_neighbor_list.h"
#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

namespace fedem_terramechanics {
namespace core {
namespace {

using Entries = std::set<std::pair<int, int>>;  // (particle, triangle)

Entries listed(const SurfaceNeighborList& list) {
  Entries out;
  for (int e = 0; e < list.entryCount(); ++e)
    for (int k = 0; k < list.triangleCount(e); ++k) out.emplace(list.particle(e), list.triangles(e)[k]);
  return out;
}

Entries bruteForce(const MeshSurface& m, const Particles& p, double skin) {
  Entries out;
  const Eigen::Isometry3d to_body = m.pose().inverse();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d c = to_body * p.position[i];
    const double reach = p.radius[i] + skin;
    for (std::size_t t = 0; t < m.mesh().triangles.size(); ++t) {
      const auto& tri = m.mesh().triangles[t];
      const ClosestPoint cp = closestPointOnTriangle(c, m.mesh().vertices[tri[0]], m.mesh().vertices[tri[1]],
                                                     m.mesh().vertices[tri[2]]);
      if ((c - cp.point).squaredNorm() < reach * reach) out.emplace(int(i), int(t));
    }
  }
  return out;
}

// A turned, moved wheel among random polydisperse spheres: every triangle within reach is listed,
// nothing else, in increasing particle order, on 1 and 2 threads alike.
TEST(SurfaceNeighborList, EqualsBruteForceOnAMovedWheel) {
  const TriangleMesh mesh = makeCylinderMesh(0.16, 0.15, 48, 3);
  MeshSurface wheel("wheel", mesh, 0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Eigen::Vector3d(0.1, 0.0, 0.12));
  pose.rotate(Eigen::AngleAxisd(0.37, Eigen::Vector3d::UnitY()));
  wheel.setMotion(pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  Particles p;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-0.15, 0.35), y(-0.15, 0.15), z(-0.1, 0.35), r(0.005, 0.007);
  for (int k = 0; k < 6000; ++k) p.add(Eigen::Vector3d(x(rng), y(rng), z(rng)), r(rng), 2500.0);
  const double skin = 0.002;
  const Entries expected = bruteForce(wheel, p, skin);
  ASSERT_GT(expected.size(), 200u);  // the set-up really puts spheres against the wheel
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    SurfaceNeighborList list;
    EXPECT_FALSE(list.valid(p.size()));
    list.build(wheel, p, skin);
    EXPECT_TRUE(list.valid(p.size()));
    EXPECT_FALSE(list.valid(p.size() + 1));
    EXPECT_EQ(listed(list), expected) << threads << " thread(s)";
    for (int e = 1; e < list.entryCount(); ++e) ASSERT_LT(list.particle(e - 1), list.particle(e));
    EXPECT_EQ(list.firstEntryFrom(0), 0);
    EXPECT_EQ(list.firstEntryFrom(int(p.size())), list.entryCount());
    const int mid = list.particle(list.entryCount() / 2);
    EXPECT_EQ(list.particle(list.firstEntryFrom(mid)), mid);
    EXPECT_EQ((list.builtPose().translation() - pose.translation()).norm(), 0.0);
    EXPECT_EQ((list.builtPose().linear() - pose.linear()).norm(), 0.0);
    list.clear();
    EXPECT_FALSE(list.valid(p.size()));
    EXPECT_EQ(list.entryCount(), 0);
  }
  omp_set_num_threads(2);
}

// Every triangle a particle can touch before the next re-sort (within radius + half the skin) is in
// its surface lists, through many re-sorts in which the fixed box's entries of particles at rest are
// carried over, while a plate moves down into the falling sand, and after it has stopped.
TEST(SurfaceNeighborList, EngineListsCoverEveryReachableTriangle) {
  DemConfig c;
  c.particle_material = Material{1e8, 0.3, 2400.0};
  c.particle_contact.friction = 0.5;
  c.particle_contact.restitution = 0.3;
  c.time_step_s = 1.5e-5;
  c.skin_m = 0.001;
  const Eigen::Vector3d lo(0.0, 0.0, 0.0), hi(0.1, 0.1, 0.12);
  c.domain_lo = lo - Eigen::Vector3d::Constant(0.05);
  c.domain_hi = hi + Eigen::Vector3d::Constant(0.1);
  DemSystem dem(c);
  dem.addSurface(std::make_shared<MeshSurface>("bin", makeOpenBoxMesh(lo, hi, 4), 0),
                 Material{7.5e10, 0.3, 2400}, ContactPairParams{});
  auto plate_mesh =
      std::make_shared<MeshSurface>("plate", makeRectangleMesh(-0.03, 0.03, -0.03, 0.03, 0.0, 4, 4), 1);
  const int plate = dem.addSurface(plate_mesh, Material{7.5e10, 0.3, 2400}, ContactPairParams{});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.0005, 0.0005), r(0.005, 0.006);
  for (int ix = 0; ix < 7; ++ix)
    for (int iy = 0; iy < 7; ++iy)
      for (int iz = 0; iz < 6; ++iz) {
        // (one draw after another: a call's arguments are evaluated in an order each compiler chooses)
        const double radius = r(rng), jz = jitter(rng), jy = jitter(rng), jx = jitter(rng);
        dem.particles().add(
            Eigen::Vector3d(0.008 + 0.014 * ix + jx, 0.008 + 0.014 * iy + jy, 0.007 + 0.014 * iz + jz),
            radius, 2400.0);
      }
  const double plate_speed = 0.2;  // m/s down, for the first 3000 steps
  double plate_z = 0.11;
  int checks = 0;
  for (int k = 0; k < 6000; ++k) {
    const bool moving = k < 3000;
    if (moving) plate_z -= plate_speed * c.time_step_s;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(0.05, 0.05, plate_z));
    plate_mesh->setMotion(pose, Eigen::Vector3d(0.0, 0.0, moving ? -plate_speed : 0.0),
                          Eigen::Vector3d::Zero());
    ASSERT_NO_THROW(dem.step()) << "step " << k;
    if (k % 100 != 99) continue;
    const Particles& p = dem.particles();
    for (int si = 0; si < dem.surfaceCount(); ++si) {
      const MeshSurface& m = *dem.surface(si).surface;
      const Entries listed_now = listed(dem.surfaceList(si));
      const Entries reachable = bruteForce(m, p, 0.5 * c.skin_m);
      for (const auto& e : reachable)
        ASSERT_TRUE(listed_now.count(e)) << "step " << k << ": surface " << si << " particle " << e.first
                                         << " triangle " << e.second << " is within reach but not listed";
      ++checks;
    }
  }
  EXPECT_EQ(checks, 120);
  EXPECT_GT(dem.neighbors().builds(), 20);  // many re-sorts happened
  // The plate went down into the sand: the test saw contacts with both surfaces.
  EXPECT_GT(bruteForce(*dem.surface(plate).surface, dem.particles(), 0.0).size() +
                bruteForce(*dem.surface(0).surface, dem.particles(), 0.0).size(),
            50u);
}

// The displacement bound is tight for a rotation: a point at the largest radius turned by phi moves
// 2 r sin(phi / 2), and the bound is exactly that (no more than the translation added to it).
TEST(SurfaceNeighborList, DisplacementBoundOfATurnIsTheChord) {
  MeshSurface wheel("wheel", makeCylinderMesh(0.16, 0.15, 48, 3), 0);
  double r_max = 0.0;
  for (const auto& v : wheel.mesh().vertices) r_max = std::max(r_max, v.norm());
  const Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.rotate(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitY()));
  wheel.setMotion(turned, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(wheel.displacementSince(start), 2.0 * r_max * std::sin(0.005), 1e-12);
  double moved = 0.0;  // no vertex moved further than the bound
  for (const auto& v : wheel.mesh().vertices) moved = std::max(moved, (turned * v - v).norm());
  EXPECT_LE(moved, wheel.displacementSince(start) + 1e-15);
  Eigen::Isometry3d shifted = turned;
  shifted.pretranslate(Eigen::Vector3d(0.003, 0.0, -0.004));
  wheel.setMotion(shifted, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(wheel.displacementSince(start), 2.0 * r_max * std::sin(0.005) + 0.005, 1e-12);
  // Not moved since: zero (a turned pose too); moved by the least step there is: more than zero.
  EXPECT_EQ(wheel.displacementSince(shifted), 0.0);
  Eigen::Isometry3d nudged = shifted;
  nudged.translation().x() = std::nextafter(nudged.translation().x(), 1.0);
  EXPECT_GT(wheel.displacementSince(nudged), 0.0);
}

}  // namespace
}  // namespace core
}  // namespace fedem_terramechanics
