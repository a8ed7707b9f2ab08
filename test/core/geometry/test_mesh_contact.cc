// Sphere-triangle contact: face, edge and vertex regions; no double counting; mesh = plane.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/geometry/closest_point.h"
#include "fedem_terramechanics/core/geometry/mesh_surface.h"
#include "fedem_terramechanics/core/rig/wheel.h"

using namespace fedem_terramechanics::core;

namespace {
double totalOverlapZ(const MeshSurface& s, const Eigen::Vector3d& c, double r, int* count = nullptr) {
  std::vector<SurfaceHit> hits;
  s.findContacts(c, r, hits);
  if (count) *count = int(hits.size());
  double sum = 0;
  for (const auto& h : hits) sum += h.overlap_m * h.normal.z();
  return sum;
}
}  // namespace

TEST(ClosestPoint, Regions) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_EQ(closestPointOnTriangle({0.2, 0.2, 1}, a, b, c).region, TriangleRegion::kFace);
  EXPECT_EQ(closestPointOnTriangle({0.5, -1, 0}, a, b, c).region, TriangleRegion::kEdgeAB);
  EXPECT_EQ(closestPointOnTriangle({1, 1, 0}, a, b, c).region, TriangleRegion::kEdgeBC);
  EXPECT_EQ(closestPointOnTriangle({-1, 0.5, 0}, a, b, c).region, TriangleRegion::kEdgeCA);
  EXPECT_EQ(closestPointOnTriangle({-1, -1, 0}, a, b, c).region, TriangleRegion::kVertexA);
  EXPECT_EQ(closestPointOnTriangle({2, -0.1, 0}, a, b, c).region, TriangleRegion::kVertexB);
  EXPECT_EQ(closestPointOnTriangle({-0.1, 2, 0}, a, b, c).region, TriangleRegion::kVertexC);
  EXPECT_TRUE(closestPointOnTriangle({0.2, 0.2, 1}, a, b, c).point.isApprox(Eigen::Vector3d(0.2, 0.2, 0)));
}

// One big triangle, a finely tessellated plane and the analytic plane z = 0 give one contact of the
// same overlap wherever the sphere touches: on a face, on an edge shared by two triangles, on a vertex
// shared by six.
TEST(MeshSurface, TessellatedPlaneCountsEachContactOnce) {
  const MeshSurface big("big", makeRectangleMesh(-10, 10, -10, 10, 0.0, 1, 1), 0);
  const MeshSurface fine("fine", makeRectangleMesh(-1, 1, -1, 1, 0.0, 20, 20), 0);
  const double r = 0.007, z = 0.0065;                   // overlap 0.5 mm
  const Eigen::Vector3d where[] = {{0.023, 0.047, z},   // face
                                   {0.05, 0.033, z},    // on an edge x = const
                                   {0.05, 0.05, z},     // on a vertex
                                   {0.025, 0.025, z},   // on a diagonal edge
                                   {0.051, 0.049, z}};  // near a vertex, within r of many triangles
  for (const auto& c : where) {
    int n_big = 0, n_fine = 0;
    const double o_big = totalOverlapZ(big, c, r, &n_big);
    const double o_fine = totalOverlapZ(fine, c, r, &n_fine);
    EXPECT_EQ(n_big, 1) << c.transpose();
    EXPECT_EQ(n_fine, 1) << c.transpose();
    EXPECT_NEAR(o_big, r - z, 1e-12);
    EXPECT_NEAR(o_fine, r - z, 1e-12) << c.transpose();
  }
}

TEST(MeshSurface, APointFarOffItsGridOrNotFiniteHasNoContacts) {
  const MeshSurface fine("fine", makeRectangleMesh(-1, 1, -1, 1, 0.0, 20, 20), 0);
  std::vector<SurfaceHit> hits;
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(1.8e184, 0.0, 0.0), Eigen::Vector3d(0.0, -1e300, 0.0),
                                   Eigen::Vector3d(NAN, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, INFINITY)}) {
    hits.clear();
    fine.findContacts(c, 0.01, hits);
    EXPECT_TRUE(hits.empty()) << c.transpose();
  }
}

TEST(MeshSurface, ConvexEdgeGivesOneContact) {
  // A ridge: two faces meeting at x = 0 along y, sloping down on both sides.
  TriangleMesh m;
  m.vertices = {{-1, -1, -1}, {0, -1, 0}, {0, 1, 0}, {-1, 1, -1}, {1, -1, -1}, {1, 1, -1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  const MeshSurface ridge("ridge", m, 0);
  std::vector<SurfaceHit> hits;
  ridge.findContacts({0.0, 0.2, 0.009}, 0.01, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].overlap_m, 0.001, 1e-12);
  EXPECT_TRUE(hits[0].normal.isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(MeshSurface, ConcaveCornerGivesOneContactPerWall) {
  const MeshSurface box("box", makeOpenBoxMesh({0, 0, 0}, {1, 1, 1}, 4), 0);
  std::vector<SurfaceHit> hits;
  box.findContacts({0.009, 0.5, 0.009}, 0.01, hits);  // touches the floor and the x = 0 wall
  ASSERT_EQ(hits.size(), 2u);
  double fx = 0, fz = 0;
  for (const auto& h : hits) {
    fx += h.overlap_m * h.normal.x();
    fz += h.overlap_m * h.normal.z();
  }
  EXPECT_NEAR(fx, 0.001, 1e-12);
  EXPECT_NEAR(fz, 0.001, 1e-12);
}

TEST(MeshSurface, MovingSurfaceReportsWorldContactsAndVelocity) {
  MeshSurface s("plate", makeRectangleMesh(-1, 1, -1, 1, 0.0, 2, 2), 0);
  const Eigen::Isometry3d pose(Eigen::Translation3d(0, 0, 0.5) *
                               Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  s.setMotion(pose, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 2));
  std::vector<SurfaceHit> hits;
  s.findContacts({0.1, 0.1, 0.495}, 0.01, hits);  // the flipped plate faces down
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].point.z(), 0.5, 1e-12);
  EXPECT_TRUE(hits[0].normal.isApprox(-Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(s.velocityAt({0.1, 0.0, 0.5}).isApprox(Eigen::Vector3d(1, 0.2, 0)));
}

// findContacts takes a face contact from the triangle's plane and edge planes (no closest-point
// search): on a tilted triangle in a moved pose, every sphere, over the face, near an edge or a
// vertex, in front or behind, gets the contact the closest-point search gives, and no other.
namespace {
// One tilted triangle, alone in its mesh, and numbers in [0, 1] from a seeded std::rand.
struct TiltedTriangle {
  const Eigen::Vector3d a{0.002, -0.004, 0.0006}, b{0.022, 0.0, -0.002}, c{0.006, 0.018, 0.004};
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  MeshSurface surface() const {
    TriangleMesh m;
    m.vertices = {a, b, c};
    m.triangles = {{0, 1, 2}};
    return MeshSurface("tri", m, 0);
  }
  explicit TiltedTriangle(unsigned seed) { std::srand(seed); }
  static double uniform() { return double(std::rand()) / RAND_MAX; }
};
}  // namespace

TEST(MeshSurface, FaceShortcutAgreesWithTheClosestPointSearch) {
  const TiltedTriangle tri(7);
  const Eigen::Vector3d &a = tri.a, &b = tri.b, &c = tri.c, &n = tri.n;
  MeshSurface s = tri.surface();
  const auto uniform = TiltedTriangle::uniform;
  const Eigen::Isometry3d pose(Eigen::Translation3d(0.2, -0.1, 0.4) *
                               Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  s.setMotion(pose, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  int faces = 0, edges_or_vertices = 0, misses = 0;
  for (int k = 0; k < 4000; ++k) {
    // Barycentric coordinates in [-0.3, 1.3]: inside and around the triangle; heights either side.
    const double u = -0.3 + 1.6 * uniform(), v = -0.3 + 1.6 * uniform();
    const double r = 0.005 + 0.002 * uniform(), h = (2.0 * uniform() - 1.0) * 1.2 * r;
    const Eigen::Vector3d body = a + u * (b - a) + v * (c - a) + h * n;
    std::vector<SurfaceHit> hits;
    s.findContacts(pose * body, r, hits);
    const ClosestPoint cp = closestPointOnTriangle(body, a, b, c);
    const double dist = (body - cp.point).norm();
    if (dist >= r) {
      EXPECT_TRUE(hits.empty()) << k;
      ++misses;
      continue;
    }
    ASSERT_EQ(hits.size(), 1u) << k;
    const SurfaceHit& hit = hits[0];
    EXPECT_EQ(hit.region, cp.region) << k;
    (cp.region == TriangleRegion::kFace ? faces : edges_or_vertices) += 1;
    EXPECT_NEAR(hit.overlap_m, r - dist, 1e-15) << k;
    EXPECT_LT((hit.point - pose * cp.point).norm(), 1e-15) << k;
    EXPECT_LT((hit.normal - pose.linear() * (body - cp.point) / dist).norm(), 1e-12) << k;
  }
  EXPECT_GT(faces, 500);  // each kind of case is met many times
  EXPECT_GT(edges_or_vertices, 300);
  EXPECT_GT(misses, 300);
}

TEST(MeshSurface, GrazingContactsOutsideAnEdgeAreFound) {
  // Spheres off the triangle's edges and corners (where findContacts first bounds the distance by the
  // edge planes and skips the closest-point search when that bound is out of reach), each sized to
  // just touch (r a part in 1e12 above the distance) or to miss (by parts in 1e12, 1e8 and 1e3): the
  // bound must never cut a contact, nor keep a miss.
  const TiltedTriangle tri(11);
  const Eigen::Vector3d &a = tri.a, &b = tri.b, &c = tri.c, &n = tri.n;
  const MeshSurface s = tri.surface();
  const auto uniform = TiltedTriangle::uniform;
  int touched = 0;
  for (int k = 0; k < 4000; ++k) {
    const double u = -0.5 + 2.0 * uniform(), v = -0.5 + 2.0 * uniform();
    if (u >= 0.0 && v >= 0.0 && u + v <= 1.0) continue;  // over the face: not the case tested here
    const Eigen::Vector3d centre = a + u * (b - a) + v * (c - a) + (2.0 * uniform() - 1.0) * 0.004 * n;
    const double dist = (centre - closestPointOnTriangle(centre, a, b, c).point).norm();
    std::vector<SurfaceHit> hits;
    s.findContacts(centre, dist * (1.0 + 1e-12), hits);
    EXPECT_EQ(hits.size(), 1u) << k;
    touched += int(hits.size());
    for (double below : {1e-12, 1e-8, 1e-3}) {  // (within the bound's margin, and past it)
      hits.clear();
      s.findContacts(centre, dist * (1.0 - below), hits);
      EXPECT_TRUE(hits.empty()) << k << " " << below;
    }
  }
  EXPECT_GT(touched, 2000);
}

TEST(TriangleMesh, CylinderIsClosedAndOutwardFacing) {
  const TriangleMesh m = makeCylinderMesh(0.16, 0.15, 48, 3);
  m.validate("cylinder");
  double volume = 0;  // divergence theorem: positive when normals face out
  for (const auto& t : m.triangles)
    volume += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6.0;
  const double polygon_area = 0.5 * 48 * 0.16 * 0.16 * std::sin(2 * M_PI / 48);
  EXPECT_NEAR(volume, polygon_area * 0.15, 1e-12);
}

TEST(TriangleMesh, DegenerateTriangleIsRefused) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  m.triangles = {{0, 1, 2}};
  EXPECT_THROW(m.validate("flat"), Error);
}

TEST(TriangleMesh, AnnularShearRingHasItsLidAndGrousers) {
  const double r_in = 0.03, r_out = 0.07, depth = 0.02;
  const int grousers = 8;
  const TriangleMesh m = makeAnnularRingMesh(r_in, r_out, depth, grousers, 0.01);
  m.validate("ring");
  double lid = 0.0, blades = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    (a.z() == 0.0 && b.z() == 0.0 && c.z() == 0.0 ? lid : blades) += area;
  }
  // The lid is a polygonal annulus (its sides are chords), the blades G rectangles (r_out - r_in) x d.
  const int n_a = int(std::ceil(2.0 * M_PI * r_out / 0.01 / grousers)) * grousers;
  EXPECT_NEAR(lid, 0.5 * n_a * std::sin(2.0 * M_PI / n_a) * (r_out * r_out - r_in * r_in), 1e-12);
  EXPECT_NEAR(blades, grousers * (r_out - r_in) * depth, 1e-12);
  EXPECT_NEAR(m.boundsMin().z(), -depth, 1e-15);
  EXPECT_NEAR(m.boundsMax().x(), r_out, 1e-15);
  // A sphere under the lid between two blades touches the lid only, pushed down; one beside a blade
  // touches the blade, pushed along the turn.
  const MeshSurface ring("ring", m, 0);
  std::vector<SurfaceHit> hits;
  const double mid = 0.5 * (r_in + r_out), between = M_PI / grousers;
  ring.findContacts({mid * std::cos(between), mid * std::sin(between), -0.009}, 0.01, hits);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits[0].normal.isApprox(-Eigen::Vector3d::UnitZ()));
  hits.clear();
  ring.findContacts({mid, 0.009, -0.015}, 0.01, hits);  // beside the blade along +x
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_TRUE(hits[0].normal.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_THROW(makeAnnularRingMesh(0.07, 0.03, depth, grousers, 0.01), Error);
}

TEST(WheelProbes, AMeshDerivedProbeRadiusCarriesTheLoadAtTheOverlapAskedFor) {
  WheelGeometry w;
  w.mesh = makeCylinderMesh(0.16, 0.15, 48, 3);  // 4 vertices across the width, 48 around
  w.from_mesh = true;
  // Upright on one column of 4; half a segment on, two columns of 4 stand level.
  EXPECT_EQ(fewestRimVerticesOnGround(w, 1e-5), 4);
  const double load = 1295.0, e_star = 2.2e6, f = 0.1;
  const double r = meshProbeRadius(w, load, e_star, f);
  // Hertz at that radius: each of the 4 probes carries load / 4 at an overlap of f r.
  const double delta = f * r;
  EXPECT_NEAR(4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(delta, 1.5), load / 4, 1e-9 * load);
  EXPECT_LT(meshProbeRadius(w, load, e_star, 0.2), r);  // a larger overlap allowed: a smaller probe
  WheelGeometry cylinder;                               // a generated cylinder has no mesh probes
  EXPECT_THROW(meshProbeRadius(cylinder, load, e_star, f), Error);
}
