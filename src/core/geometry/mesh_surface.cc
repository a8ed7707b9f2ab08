#include "fedem_terramechanics/core/geometry/mesh_surface.h"

#include <algorithm>
#include <cmath>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

MeshSurface::MeshSurface(std::string name, TriangleMesh mesh, int material)
    : name_(std::move(name)), mesh_(std::move(mesh)), material_(material) {
  mesh_.validate(name_);
  face_tests_.reserve(mesh_.size());
  for (const auto& t : mesh_.triangles) {
    const auto& a = mesh_.vertices[t[0]];
    const auto& b = mesh_.vertices[t[1]];
    const auto& c = mesh_.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    FaceTest f;
    f.normal = n;
    f.offset = n.dot(a);
    // In-plane normals of the edges, pointing into the triangle (n x edge, edges counter-clockwise
    // about n).
    f.edge_normal[0] = n.cross(b - a), f.edge_offset[0] = f.edge_normal[0].dot(a);
    f.edge_normal[1] = n.cross(c - b), f.edge_offset[1] = f.edge_normal[1].dot(b);
    f.edge_normal[2] = n.cross(a - c), f.edge_offset[2] = f.edge_normal[2].dot(c);
    for (int k = 0; k < 3; ++k) f.edge_inv_len2[k] = 1.0 / f.edge_normal[k].squaredNorm();
    face_tests_.push_back(f);
  }
  for (const auto& v : mesh_.vertices) vertex_reach_m_ = std::max(vertex_reach_m_, v.norm());
  buildGrid();
}

void MeshSurface::buildGrid() {
  const Eigen::Vector3d lo = mesh_.boundsMin(), hi = mesh_.boundsMax();
  // Cell edge: the mean triangle extent, but no more than ~64^3 cells over the bounds.
  double mean_extent = 0.0;
  for (const auto& t : mesh_.triangles) {
    Eigen::Vector3d tlo = mesh_.vertices[t[0]], thi = tlo;
    for (int k = 1; k < 3; ++k) {
      tlo = tlo.cwiseMin(mesh_.vertices[t[k]]);
      thi = thi.cwiseMax(mesh_.vertices[t[k]]);
    }
    mean_extent += (thi - tlo).maxCoeff();
  }
  mean_extent /= double(mesh_.size());
  const double span = (hi - lo).maxCoeff();
  cell_m_ = std::max({mean_extent, span / 64.0, 1e-6});
  grid_lo_ = lo - Eigen::Vector3d::Constant(1e-9);
  nx_ = std::max(1, int(std::ceil((hi.x() - grid_lo_.x()) / cell_m_)) + 1);
  ny_ = std::max(1, int(std::ceil((hi.y() - grid_lo_.y()) / cell_m_)) + 1);
  nz_ = std::max(1, int(std::ceil((hi.z() - grid_lo_.z()) / cell_m_)) + 1);
  auto cellRange = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, Eigen::Array3i& c0,
                       Eigen::Array3i& c1) {
    for (int k = 0; k < 3; ++k) {
      const int n = k == 0 ? nx_ : (k == 1 ? ny_ : nz_);
      c0[k] = std::clamp(int(std::floor((a[k] - grid_lo_[k]) / cell_m_)), 0, n - 1);
      c1[k] = std::clamp(int(std::floor((b[k] - grid_lo_[k]) / cell_m_)), 0, n - 1);
    }
  };
  std::vector<int> count(std::size_t(nx_) * ny_ * nz_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      cell_start_.assign(count.size(), 0);
      for (std::size_t c = 1; c < count.size(); ++c) cell_start_[c] = cell_start_[c - 1] + count[c - 1];
      cell_items_.assign(cell_start_.back(), -1);
      std::fill(count.begin(), count.end(), 0);
    }
    for (int t = 0; t < int(mesh_.size()); ++t) {
      const auto& tri = mesh_.triangles[t];
      Eigen::Vector3d tlo = mesh_.vertices[tri[0]], thi = tlo;
      for (int k = 1; k < 3; ++k) {
        tlo = tlo.cwiseMin(mesh_.vertices[tri[k]]);
        thi = thi.cwiseMax(mesh_.vertices[tri[k]]);
      }
      Eigen::Array3i c0, c1;
      cellRange(tlo, thi, c0, c1);
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x) {
            const std::size_t c = (std::size_t(z) * ny_ + y) * nx_ + x;
            if (pass == 1) cell_items_[cell_start_[c] + count[c]] = t;
            ++count[c];
          }
    }
  }
}

void MeshSurface::setMotion(const Eigen::Isometry3d& pose, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& w) {
  pose_ = pose;
  inverse_pose_ = pose.inverse();
  identity_pose_ = pose.matrix() == Eigen::Matrix4d::Identity();
  linear_velocity_ = v;
  angular_velocity_ = w;
}

void MeshSurface::candidates(const Eigen::Vector3d& centre_world, double reach, std::vector<int>& out) const {
  out.clear();
  const Eigen::Vector3d c = inverse_pose_ * centre_world;  // body frame
  int lo[3], hi[3];
  const int n[3] = {nx_, ny_, nz_};
  for (int k = 0; k < 3; ++k) {
    // Clamped to the grid before the conversion to int: a point far outside it (or not finite) has
    // no candidates, whatever its coordinates.
    const double first = std::floor((c[k] - reach - grid_lo_[k]) / cell_m_),
                 last = std::floor((c[k] + reach - grid_lo_[k]) / cell_m_);
    if (!(last >= 0.0 && first < n[k])) return;
    lo[k] = first > 0.0 ? int(first) : 0;
    hi[k] = last < n[k] - 1 ? int(last) : n[k] - 1;
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x) {
        const std::size_t cell = (std::size_t(z) * ny_ + y) * nx_ + x;
        for (int i = cell_start_[cell]; i < cell_start_[cell + 1]; ++i) out.push_back(cell_items_[i]);
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

Eigen::AlignedBox3d MeshSurface::worldBounds() const {
  const Eigen::AlignedBox3d local(mesh_.boundsMin(), mesh_.boundsMax());
  Eigen::AlignedBox3d world;
  for (int c = 0; c < 8; ++c)
    world.extend(pose_ * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  return world;
}

double MeshSurface::displacementSince(const Eigen::Isometry3d& pose) const {
  // Every vertex v moves by |(R1 - R0) v + (t1 - t0)| <= ||R1 - R0||_2 |v| + |t1 - t0|, and the
  // spectral norm of R1 - R0 = R0 (R0^T R1 - I) is 2 sin(phi / 2), phi the angle of R0^T R1.
  // (The farthest vertex is found once, with the mesh; a surface that has not moved, a bin, has moved
  // by zero.)
  if (pose.matrix() == pose_.matrix()) return 0.0;
  const double phi = Eigen::AngleAxisd(pose.linear().transpose() * pose_.linear()).angle();
  return 2.0 * std::sin(0.5 * phi) * vertex_reach_m_ + (pose_.translation() - pose.translation()).norm();
}

void MeshSurface::findContacts(const Eigen::Vector3d& centre_world, double radius,
                               std::vector<SurfaceHit>& out) const {
  thread_local std::vector<int> found;
  candidates(centre_world, radius, found);
  if (found.empty()) return;
  findContactsAmong(centre_world, radius, found.data(), int(found.size()), out);
}

void MeshSurface::findContactsAmong(const Eigen::Vector3d& centre_world, double radius, const int* triangles,
                                    int count, std::vector<SurfaceHit>& out) const {
  // (A surface at rest at the origin, as bins and terrain strips are, needs no transform: for finite
  // coordinates the identity gives back the same numbers.)
  const Eigen::Vector3d c = identity_pose_ ? centre_world : inverse_pose_ * centre_world;  // body frame
  // The hits are appended to `out` in the body frame, ranked and merged there, and the kept ones moved
  // to the world frame: `out` is the caller's buffer, kept from call to call (no allocation, and no
  // scratch array to initialise on every call).
  const std::size_t base = out.size();
  appendHits(c, radius, triangles, count, out);
  SurfaceHit* hits = out.data() + base;
  const int n_hits = int(out.size() - base);
  if (n_hits == 0) return;
  if (n_hits == 1) {  // the common case: nothing to rank or merge
    toWorld(hits[0]);
    return;
  }
  const int n_kept = rankAndMerge(hits, n_hits, radius);
  out.resize(base + std::size_t(n_kept));
  for (int k = 0; k < n_kept; ++k) toWorld(out[base + std::size_t(k)]);
}

void MeshSurface::appendHits(const Eigen::Vector3d& c, double radius, const int* triangles, int count,
                             std::vector<SurfaceHit>& out) const {
  const double r2 = radius * radius;
  for (int q = 0; q < count; ++q) {
    const int t = triangles[q];
    // The plane first: a sphere farther from it than its radius misses the triangle (its distance to
    // the triangle is at least that), and one whose centre lies over the triangle's interior touches
    // the face at the centre's projection, the face normal its contact normal (no square root).
    // Anything else (an edge or vertex region, or the boundary itself) takes the full closest-point
    // search.
    const FaceTest& f = face_tests_[t];
    const double height = f.normal.dot(c) - f.offset;
    if (std::abs(height) >= radius) continue;
    const double e0 = f.edge_normal[0].dot(c), e1 = f.edge_normal[1].dot(c), e2 = f.edge_normal[2].dot(c);
    if (e0 > f.edge_offset[0] && e1 > f.edge_offset[1] && e2 > f.edge_offset[2]) {
      out.emplace_back();
      SurfaceHit& h = out.back();
      h.point = c - height * f.normal;
      // (A centre exactly on the face takes the face normal, as below.)
      h.normal = height >= 0.0 ? f.normal : Eigen::Vector3d(-f.normal);
      h.overlap_m = radius - std::abs(height);
      h.triangle = t;
      h.region = TriangleRegion::kFace;
      continue;
    }
    // Outside an edge's plane (which holds the triangle on its inner side) by d at height h: the
    // triangle is at least sqrt(h^2 + d^2) away. Out of reach by that bound, with a margin (a part
    // in 1e9 of r^2) far beyond either computation's rounding, the closest-point search would miss it
    // too and is not run (most spheres resting on a face see the neighbouring triangles of its plane
    // so).
    const double out_of_reach = r2 * (1.0 + 1e-9) - height * height;
    const double d0 = f.edge_offset[0] - e0, d1 = f.edge_offset[1] - e1, d2 = f.edge_offset[2] - e2;
    if ((d0 > 0.0 && d0 * d0 * f.edge_inv_len2[0] >= out_of_reach) ||
        (d1 > 0.0 && d1 * d1 * f.edge_inv_len2[1] >= out_of_reach) ||
        (d2 > 0.0 && d2 * d2 * f.edge_inv_len2[2] >= out_of_reach))
      continue;
    const auto& tri = mesh_.triangles[t];
    const ClosestPoint cp =
        closestPointOnTriangle(c, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
    const Eigen::Vector3d d = c - cp.point;
    const double dist2 = d.squaredNorm();
    if (dist2 >= r2) continue;
    const double dist = std::sqrt(dist2);
    out.emplace_back();
    SurfaceHit& h = out.back();
    h.point = cp.point;
    // A sphere centre exactly on the surface takes the face normal.
    h.normal = dist > 1e-12 * radius ? Eigen::Vector3d(d / dist) : f.normal;
    h.overlap_m = radius - dist;
    h.triangle = t;
    h.region = cp.region;
  }
}

int MeshSurface::rankAndMerge(SurfaceHit* hits, int n_hits, double radius) const {
  // A hit is "planar" when the sphere centre lies straight above it along its triangle's normal (every
  // face hit, and an edge or vertex hit whose centre is exactly over that edge or vertex): its plane
  // then holds the sphere's closest approach to the whole flat neighbourhood. Planar and deeper hits
  // go first; a hit is dropped when it coincides with a kept one (a shared edge or vertex, or the
  // same point reported by both triangles of an edge) or lies in the plane of a kept planar hit (the
  // boundary of that flat region seen from a neighbour). Genuine corners (floor and wall) keep both.
  auto planar = [&](const SurfaceHit& h) {
    return h.region == TriangleRegion::kFace || h.normal.dot(face_tests_[h.triangle].normal) > 1.0 - 1e-12;
  };
  auto before = [&](const SurfaceHit& a, const SurfaceHit& b) {
    const bool pa = planar(a), pb = planar(b);
    if (pa != pb) return pa;
    return a.overlap_m > b.overlap_m;
  };
  for (int q = 1; q < n_hits; ++q)  // insertion sort: stable, and no allocation for a handful
    for (int k = q; k > 0 && before(hits[k], hits[k - 1]); --k) std::swap(hits[k], hits[k - 1]);
  const double tol = 1e-9 + 1e-7 * radius;
  int n_kept = 0;  // the kept hits are moved to the front of `hits`
  for (int q = 0; q < n_hits; ++q) {
    const SurfaceHit h = hits[q];
    bool keep = true;
    for (int k = 0; k < n_kept && keep; ++k) {
      const SurfaceHit& a = hits[k];
      if ((a.point - h.point).norm() < tol) keep = false;
      if (planar(a) && std::abs(face_tests_[a.triangle].normal.dot(h.point - a.point)) < tol) keep = false;
    }
    if (!keep) continue;
    hits[n_kept++] = h;
  }
  return n_kept;
}

void MeshSurface::toWorld(SurfaceHit& h) const {
  if (identity_pose_) return;
  h.point = pose_ * h.point;
  h.normal = pose_.linear() * h.normal;
}

}  // namespace core
}  // namespace fedem_terramechanics
