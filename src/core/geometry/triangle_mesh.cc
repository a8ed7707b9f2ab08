#include "fedem_terramechanics/core/geometry/triangle_mesh.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {
namespace {

// Grid of nu x nv quads from `origin` along u and v (the full edges); the normal is u x v.
void addQuadGrid(TriangleMesh& m, const Eigen::Vector3d& origin, const Eigen::Vector3d& u,
                 const Eigen::Vector3d& v, int nu, int nv) {
  const int base = static_cast<int>(m.vertices.size());
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) m.vertices.push_back(origin + u * (double(i) / nu) + v * (double(j) / nv));
  auto id = [&](int i, int j) { return base + j * (nu + 1) + i; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

}  // namespace

void TriangleMesh::validate(const std::string& what) const {
  if (triangles.empty()) throw Error(what + ": mesh has no triangles");
  const int n = static_cast<int>(vertices.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k)
      if (triangles[t][k] < 0 || triangles[t][k] >= n)
        throw Error(what + ": triangle " + std::to_string(t) + " refers to vertex " +
                    std::to_string(triangles[t][k]) + " of " + std::to_string(n));
    const auto& a = vertices[triangles[t][0]];
    const auto& b = vertices[triangles[t][1]];
    const auto& c = vertices[triangles[t][2]];
    if (!a.allFinite() || !b.allFinite() || !c.allFinite())
      throw Error(what + ": triangle " + std::to_string(t) + " has a non-finite vertex");
    if ((b - a).cross(c - a).norm() <= 1e-20)
      throw Error(what + ": triangle " + std::to_string(t) + " is degenerate (zero area)");
  }
}

Eigen::Vector3d TriangleMesh::boundsMin() const {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY);
  for (const auto& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Eigen::Vector3d TriangleMesh::boundsMax() const {
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

TriangleMesh makeCylinderMesh(double radius, double width, int n_around, int n_across) {
  if (radius <= 0.0 || width <= 0.0 || n_around < 3 || n_across < 1)
    throw Error("makeCylinderMesh: need radius > 0, width > 0, segments_around >= 3, segments_across >= 1");
  TriangleMesh m;
  auto id = [&](int i, int j) { return j * n_around + (i % n_around); };
  for (int j = 0; j <= n_across; ++j) {
    const double y = -0.5 * width + width * j / n_across;
    for (int i = 0; i < n_around; ++i) {
      const double th = 2.0 * M_PI * i / n_around;
      m.vertices.emplace_back(radius * std::cos(th), y, radius * std::sin(th));
    }
  }
  for (int j = 0; j < n_across; ++j)
    for (int i = 0; i < n_around; ++i) {
      m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
      m.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
    }
  const int c_minus = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, -0.5 * width, 0.0);
  const int c_plus = c_minus + 1;
  m.vertices.emplace_back(0.0, 0.5 * width, 0.0);
  for (int i = 0; i < n_around; ++i) {
    m.triangles.push_back({c_minus, id(i, 0), id(i + 1, 0)});
    m.triangles.push_back({c_plus, id(i + 1, n_across), id(i, n_across)});
  }
  return m;
}

TriangleMesh makeRectangleMesh(double x0, double x1, double y0, double y1, double z0, int nx, int ny) {
  if (!(x1 > x0) || !(y1 > y0) || nx < 1 || ny < 1)
    throw Error("makeRectangleMesh: need x1 > x0, y1 > y0 and at least one cell each way");
  TriangleMesh m;
  addQuadGrid(m, {x0, y0, z0}, {x1 - x0, 0, 0}, {0, y1 - y0, 0}, nx, ny);
  return m;
}

TriangleMesh makeAnnularRingMesh(double r_in, double r_out, double depth, int grousers, double cell) {
  if (!(r_in > 0.0 && r_out > r_in && depth > 0.0 && grousers >= 1 && cell > 0.0))
    throw Error("makeAnnularRingMesh: need 0 < r_in < r_out, depth > 0, grousers >= 1 and cell > 0");
  TriangleMesh m;
  // The lid: n_r rings of n_a vertices; n_a a multiple of the grousers, so that each blade's top edge
  // lies on a spoke of the lid.
  const int n_r = std::max(1, int(std::ceil((r_out - r_in) / cell)));
  const int per = std::max(1, int(std::ceil(2.0 * M_PI * r_out / cell / grousers)));
  const int n_a = std::max(8, per * grousers);
  auto id = [&](int i, int k) { return k * n_a + (i % n_a); };
  for (int k = 0; k <= n_r; ++k) {
    const double r = r_in + (r_out - r_in) * k / n_r;
    for (int i = 0; i < n_a; ++i) {
      const double th = 2.0 * M_PI * i / n_a;
      m.vertices.emplace_back(r * std::cos(th), r * std::sin(th), 0.0);
    }
  }
  for (int k = 0; k < n_r; ++k)
    for (int i = 0; i < n_a; ++i) {
      m.triangles.push_back({id(i, k), id(i + 1, k), id(i + 1, k + 1)});
      m.triangles.push_back({id(i, k), id(i + 1, k + 1), id(i, k + 1)});
    }
  const int n_z = std::max(1, int(std::ceil(depth / cell)));
  for (int g = 0; g < grousers; ++g) {
    const double th = 2.0 * M_PI * g / grousers;
    const Eigen::Vector3d radial(std::cos(th), std::sin(th), 0.0);
    addQuadGrid(m, r_in * radial, (r_out - r_in) * radial, Eigen::Vector3d(0.0, 0.0, -depth), n_r, n_z);
  }
  return m;
}

TriangleMesh makeOpenBoxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n,
                             double front_top_z) {
  const Eigen::Vector3d d = hi - lo;
  if (!(d.array() > 0.0).all() || n < 1) throw Error("makeOpenBoxMesh: need hi > lo and cells_per_edge >= 1");
  if (!std::isnan(front_top_z) && !(front_top_z > lo.z() && front_top_z <= hi.z()))
    throw Error("makeOpenBoxMesh: the front wall's top must lie above the floor and not above the box");
  const Eigen::Vector3d ex(d.x(), 0, 0), ey(0, d.y(), 0), ez(0, 0, d.z());
  const Eigen::Vector3d ez_front(0, 0, std::isnan(front_top_z) ? d.z() : front_top_z - lo.z());
  TriangleMesh m;
  addQuadGrid(m, lo, ex, ey, n, n);                        // floor, +z
  addQuadGrid(m, lo, ey, ez_front, n, n);                  // x = lo (the front), +x
  addQuadGrid(m, {hi.x(), lo.y(), lo.z()}, ez, ey, n, n);  // x = hi, -x
  addQuadGrid(m, lo, ez, ex, n, n);                        // y = lo, +y
  addQuadGrid(m, {lo.x(), hi.y(), lo.z()}, ex, ez, n, n);  // y = hi, -y
  return m;
}

void appendMesh(TriangleMesh& mesh, const TriangleMesh& other) {
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
}

}  // namespace core
}  // namespace fedem_terramechanics
