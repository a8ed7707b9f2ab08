#include "fedem_terramechanics/core/bed/bed_generation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

namespace fedem_terramechanics {
namespace core {
namespace {

// Smallest phi in (eps, phi_max] with A cos(phi) + B sin(phi) = C, where the left side starts above C
// (the contact is open at phi = 0) and crosses it; INFINITY when there is none.
double firstCrossing(double A, double B, double C, double phi_max) {
  const double M = std::hypot(A, B);
  if (M < 1e-300 || std::abs(C) > M) return INFINITY;
  const double delta = std::atan2(B, A), a = std::acos(std::max(-1.0, std::min(1.0, C / M)));
  double best = INFINITY;
  for (double base : {delta - a, delta + a})
    for (int k = -2; k <= 2; ++k) {
      const double phi = base + 2.0 * M_PI * k;
      if (phi > 1e-12 && phi <= phi_max && phi < best) best = phi;
    }
  return best;
}

// Spheres binned into cubic cells; supports moving a sphere from one cell to another.
class SphereGrid {
 public:
  SphereGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double cell) : lo_(lo), cell_(cell) {
    for (int k = 0; k < 3; ++k) dims_[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) / cell)) + 1);
    cells_.resize(std::size_t(dims_[0]) * dims_[1] * dims_[2]);
  }
  void insert(int id, const Eigen::Vector3d& p) { cells_[cellOf(p)].push_back(id); }
  void remove(int id, const Eigen::Vector3d& p) {
    auto& c = cells_[cellOf(p)];
    c.erase(std::find(c.begin(), c.end(), id));
  }
  template <typename F>
  void forEachInBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, F&& f) const {
    int c0[3], c1[3];
    for (int k = 0; k < 3; ++k) {
      c0[k] = clampIndex(int(std::floor((std::min(a[k], b[k]) - lo_[k]) / cell_)), k);
      c1[k] = clampIndex(int(std::floor((std::max(a[k], b[k]) - lo_[k]) / cell_)), k);
    }
    for (int x = c0[0]; x <= c1[0]; ++x)
      for (int y = c0[1]; y <= c1[1]; ++y)
        for (int z = c0[2]; z <= c1[2]; ++z)
          for (int id : cells_[(std::size_t(x) * dims_[1] + y) * dims_[2] + z]) f(id);
  }

 private:
  int clampIndex(int i, int k) const { return std::min(std::max(i, 0), dims_[k] - 1); }
  std::size_t cellOf(const Eigen::Vector3d& p) const {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = clampIndex(int(std::floor((p[k] - lo_[k]) / cell_)), k);
    return (std::size_t(c[0]) * dims_[1] + c[1]) * dims_[2] + c[2];
  }
  Eigen::Vector3d lo_;
  double cell_;
  int dims_[3];
  std::vector<std::vector<int>> cells_;
};

// The state shared by the methods: spheres, the grid of the spheres that queries may see, the box.
struct Builder {
  const BedGenerationConfig& c;
  std::mt19937_64 rng;
  std::vector<Sphere> spheres;
  SphereGrid grid;
  long queries = 0;

  explicit Builder(const BedGenerationConfig& config)
      : c(config), rng(config.seed), grid(config.box_lo, config.box_hi, 2.0 * config.radius_max_m) {}

  double randomRadius() {
    return std::uniform_real_distribution<double>(c.radius_min_m, c.radius_max_m)(rng);
  }

  bool overlaps(const Eigen::Vector3d& p, double r) {
    bool hit = false;
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(r + c.radius_max_m);
    grid.forEachInBox(p - reach, p + reach, [&](int j) {
      ++queries;
      const double d = r + spheres[j].radius_m;
      if (!hit && (spheres[j].position_m - p).squaredNorm() < d * d) hit = true;
    });
    return hit;
  }

  void add(const Eigen::Vector3d& p, double r) {
    spheres.push_back({p, r});
    grid.insert(int(spheres.size()) - 1, p);
  }

  // Random sequential placement in [z0, z1] until the loose fraction, the target count or
  // max_failures consecutive misses. Returns the number placed.
  int fillRandom(double z0, double z1, int limit) {
    const Eigen::Vector3d lo = c.box_lo, hi = c.box_hi;
    const double volume = (hi.x() - lo.x()) * (hi.y() - lo.y()) * (z1 - z0);
    double solid = 0.0;
    int placed = 0, failures = 0;
    // The radius is drawn once and kept until the sphere is placed: retrying with a new radius would
    // favour small spheres and skew the distribution.
    double r = randomRadius();
    while (failures < c.max_failures && solid < c.loose_fraction * volume && placed < limit) {
      if (z1 - z0 < 2.0 * r) break;
      std::uniform_real_distribution<double> ux(lo.x() + r, hi.x() - r), uy(lo.y() + r, hi.y() - r),
          uz(z0 + r, z1 - r);
      const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
      if (overlaps(p, r)) {
        ++failures;
        continue;
      }
      add(p, r);
      solid += 4.0 / 3.0 * M_PI * r * r * r;
      ++placed;
      failures = 0;
      r = randomRadius();
    }
    return placed;
  }

  double sweep(int i, const Eigen::Vector3d& d) { return sweepHit(i, d, nullptr); }

  // How far sphere i can move along unit d before it touches a sphere the grid holds (hit = its id)
  // or the box (hit = -1).
  double sweepHit(int i, const Eigen::Vector3d& d, int* hit_out) {
    int hit = -1;
    const Eigen::Vector3d p = spheres[i].position_m;
    const double r = spheres[i].radius_m;
    double t = INFINITY;
    for (int k = 0; k < 3; ++k) {
      if (d[k] < -1e-12) t = std::min(t, (p[k] - r - c.box_lo[k]) / -d[k]);
      if (d[k] > 1e-12) t = std::min(t, (c.box_hi[k] - r - p[k]) / d[k]);
    }
    t = std::max(t, 0.0);
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(r + c.radius_max_m);
    const Eigen::Vector3d end = p + t * d;
    grid.forEachInBox(p.cwiseMin(end) - reach, p.cwiseMax(end) + reach, [&](int j) {
      if (j == i) return;
      ++queries;
      const Eigen::Vector3d w = p - spheres[j].position_m;
      const double big_r = r + spheres[j].radius_m;
      const double b = w.dot(d), cc = w.squaredNorm() - big_r * big_r;
      if (b >= 0.0) return;  // moving apart
      const double disc = b * b - cc;
      if (disc < 0.0) return;  // passes by
      const double at = std::max(0.0, -b - std::sqrt(disc));
      if (at < t) {
        t = at;
        hit = j;
      }
    });
    if (hit_out) *hit_out = hit;
    return std::max(0.0, t - 1e-9);
  }

  // Drop and roll under gravity (Visscher & Bolsterli 1972): fall until a contact, roll over one
  // support, then along the groove of two, until the floor, a wall or three supports hold the sphere
  // (its centre above their triangle). The sphere only ever moves downhill and never overlaps.
  void settle(int i) {
    std::vector<int> supports;
    for (int iter = 0; iter < 64; ++iter) {
      const Move m = supports.empty()       ? fall(i, supports)
                     : supports.size() == 1 ? rollOverOne(i, supports)
                                            : rollInGroove(i, supports);
      if (m == Move::kHeld) return;
    }
  }

  // One move of settle, on the sphere's supports: after it the sphere rests, or moves on. The moves
  // are always inlined: a bed depends on every rounding of its making, and compiled as one body with
  // settle their arithmetic is contracted the same whatever the inliner decides, so a seed keeps
  // giving the same bed.
  enum class Move { kOn, kHeld };

  // No support: straight down until a sphere (then its one support), the floor or a wall.
  __attribute__((always_inline)) Move fall(int i, std::vector<int>& supports) {
    const Eigen::Vector3d down(0, 0, -1);
    int hit = -2;
    const double t = sweepHit(i, down, &hit);
    relocate(i, spheres[i].position_m + t * down);
    if (hit < 0) return Move::kHeld;  // floor or wall
    supports = {hit};
    return Move::kOn;
  }

  // One support j: roll over it, down to its equator (then it falls) or into a second support.
  __attribute__((always_inline)) Move rollOverOne(int i, std::vector<int>& supports) {
    const Eigen::Vector3d down(0, 0, -1);
    const Eigen::Vector3d& p = spheres[i].position_m;
    const int j = supports[0];
    const Eigen::Vector3d cj = spheres[j].position_m;
    const double rj = spheres[i].radius_m + spheres[j].radius_m;
    const Eigen::Vector3d n = (p - cj) / (p - cj).norm();
    const double elev = std::asin(std::max(-1.0, std::min(1.0, n.z())));
    if (elev <= 1e-9) {  // at or below the equator of its support: it falls
      supports.clear();
      return Move::kOn;
    }
    Eigen::Vector3d u = down - down.dot(n) * n;
    if (u.norm() < 1e-9) u = n.unitOrthogonal();  // balanced on top: any way is downhill
    u.normalize();
    // Roll over the great circle c_j + rj (n cos phi + u sin phi) down to the equator.
    double phi = elev;
    int hit = -2;
    rollCandidates(i, cj, rj, n, u, phi, hit, supports);
    relocate(i, cj + rj * (n * std::cos(phi) + u * std::sin(phi)));
    if (hit == -2) {  // reached the equator
      supports.clear();
      return Move::kOn;
    }
    if (hit < 0) return Move::kHeld;  // floor or wall
    supports.push_back(hit);
    return Move::kOn;
  }

  // Two supports j, k: roll along the circle of centres touching both, to its lowest point or a third.
  __attribute__((always_inline)) Move rollInGroove(int i, std::vector<int>& supports) {
    const Eigen::Vector3d down(0, 0, -1);
    const Eigen::Vector3d& p = spheres[i].position_m;
    const double r = spheres[i].radius_m;
    const int j = supports[0], k = supports[1];
    const Eigen::Vector3d cj = spheres[j].position_m, ck = spheres[k].position_m;
    const double Rj = r + spheres[j].radius_m, Rk = r + spheres[k].radius_m, L = (ck - cj).norm();
    const Eigen::Vector3d e = (ck - cj) / L;
    const double a = (Rj * Rj - Rk * Rk + L * L) / (2.0 * L);
    const double rho = std::sqrt(std::max(0.0, Rj * Rj - a * a));
    const Eigen::Vector3d q = cj + a * e;
    if (rho < 1e-12) return Move::kHeld;
    Eigen::Vector3d m = (p - q) - (p - q).dot(e) * e;
    m.normalize();
    // Compressive contacts? The part of the weight not along the groove must push on both.
    Eigen::Vector3d t = e.cross(m);
    if (t.z() > 0.0) t = -t;
    const Eigen::Vector3d g_perp = down - down.dot(t) * t;
    const Eigen::Vector3d nj = (p - cj).normalized(), nk = (p - ck).normalized();
    // Solve -g_perp = fj nj + fk nk in the plane of (nj, nk).
    const double jj = nj.dot(nj), jk = nj.dot(nk), kk = nk.dot(nk), bj = -g_perp.dot(nj),
                 bk = -g_perp.dot(nk);
    const double det = jj * kk - jk * jk;
    const double fj = det > 1e-14 ? (bj * kk - bk * jk) / det : 1.0,
                 fk = det > 1e-14 ? (bk * jj - bj * jk) / det : 1.0;
    if (fj < 0.0 || fk < 0.0) {  // it leaves the support that would have to pull
      supports = {fj < 0.0 ? k : j};
      return Move::kOn;
    }
    if (std::abs(t.z()) < 1e-9) return Move::kHeld;  // the bottom of the groove: held by two supports
    // Roll to the lowest point of the circle at most.
    const double gamma = std::atan2(t.z(), m.z());
    double phi = std::fmod(gamma + M_PI + 4.0 * M_PI, 2.0 * M_PI);
    int hit = -2;
    rollCandidates(i, q, rho, m, t, phi, hit, supports);
    relocate(i, q + rho * (m * std::cos(phi) + t * std::sin(phi)));
    if (hit < 0) return Move::kHeld;  // the bottom of the groove (-2), the floor or a wall
    // Three supports: held if the centre is above their triangle; else roll on the pair that
    // leads away from the third.
    const Eigen::Vector3d cl = spheres[hit].position_m;
    if (aboveTriangle(p, cj, ck, cl)) return Move::kHeld;
    if (pairLeadsAway(i, j, hit, ck))
      supports = {j, hit};
    else if (pairLeadsAway(i, k, hit, cj))
      supports = {k, hit};
    else
      return Move::kHeld;  // wedged: every groove leads into the third support
    return Move::kOn;
  }

  static bool aboveTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
    auto cross = [](const Eigen::Vector3d& o, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
      return (u.x() - o.x()) * (v.y() - o.y()) - (u.y() - o.y()) * (v.x() - o.x());
    };
    const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
    const bool neg = d1 < 0 || d2 < 0 || d3<0, pos = d1> 0 || d2 > 0 || d3 > 0;
    return !(neg && pos);
  }

  // Does rolling in the groove of (j, l) move sphere i away from the centre `other`?
  bool pairLeadsAway(int i, int j, int l, const Eigen::Vector3d& other) const {
    const Eigen::Vector3d p = spheres[i].position_m, cj = spheres[j].position_m, cl = spheres[l].position_m;
    const Eigen::Vector3d e = (cl - cj).normalized();
    Eigen::Vector3d m = (p - cj) - (p - cj).dot(e) * e;
    m.normalize();
    Eigen::Vector3d t = e.cross(m);
    if (t.z() > 0.0) t = -t;
    return t.dot(p - other) > 0.0;
  }

  // Along the arc centre + R (a cos phi + b sin phi), phi in (0, phi]: the first contact with a sphere
  // (hit = its id), the floor or a wall (hit = -1); phi is shortened to it. Supports are skipped.
  void rollCandidates(int i, const Eigen::Vector3d& centre, double R, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double& phi, int& hit, const std::vector<int>& skip) {
    const double r = spheres[i].radius_m;
    // Box planes: centre_k + R (a_k cos + b_k sin) = lo_k + r  (and hi_k - r).
    for (int k = 0; k < 3; ++k) {
      const double lo = c.box_lo[k] + r - centre[k], hi = c.box_hi[k] - r - centre[k];
      // Touching a wall at the start and moving out through it: blocked at once.
      const double tol = 1e-9 * R;
      if ((R * a[k] - lo < tol && b[k] < 0.0) || (hi - R * a[k] < tol && b[k] > 0.0)) {
        phi = 0.0;
        hit = -1;
        return;
      }
      double f = firstCrossing(R * a[k], R * b[k], lo, phi);  // from above lo
      if (f < phi) {
        phi = f;
        hit = -1;
      }
      f = firstCrossing(-R * a[k], -R * b[k], -hi, phi);  // from below hi
      if (f < phi) {
        phi = f;
        hit = -1;
      }
    }
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(R + r + c.radius_max_m);
    grid.forEachInBox(centre - reach, centre + reach, [&](int k) {
      if (k == i || std::find(skip.begin(), skip.end(), k) != skip.end()) return;
      ++queries;
      // |centre + R(a cos + b sin) - c_k|^2 = Rk^2  ->  2R w.a cos + 2R w.b sin = Rk^2 - |w|^2 - R^2.
      const Eigen::Vector3d w = centre - spheres[k].position_m;
      const double Rk = r + spheres[k].radius_m;
      const double C = Rk * Rk - w.squaredNorm() - R * R;
      // Touching at the start and moving into it: blocked at once.
      const double gap = (centre + R * a - spheres[k].position_m).norm() - Rk;
      if (gap < 1e-9 * Rk && w.dot(b) < 0.0) {
        phi = 0.0;
        hit = k;
        return;
      }
      const double f = firstCrossing(-2.0 * R * w.dot(a), -2.0 * R * w.dot(b), -C, phi);
      if (f < phi) {
        phi = f;
        hit = k;
      }
    });
    phi = std::max(0.0, phi - 1e-12);
  }

  void relocate(int i, const Eigen::Vector3d& q) {
    grid.remove(i, spheres[i].position_m);
    spheres[i].position_m = q;
    grid.insert(i, q);
  }

  void move(int i, const Eigen::Vector3d& d) {
    const double t = sweep(i, d);
    if (t <= 0.0) return;
    grid.remove(i, spheres[i].position_m);
    spheres[i].position_m += t * d;
    grid.insert(i, spheres[i].position_m);
  }

  // One compression pass over spheres [first, end): the one furthest along d moves first.
  void compress(int first, int end, const Eigen::Vector3d& d) {
    std::vector<int> order;
    for (int i = first; i < end; ++i) order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return spheres[a].position_m.dot(d) > spheres[b].position_m.dot(d); });
    const bool gravity = d.z() < -1.0 + 1e-12;
    for (int i : order) {
      if (gravity && c.rolling)
        settle(i);
      else
        move(i, d);
    }
  }

  // The gravity pass, then compression_passes tilted ones (V = a V_g + b V_n).
  void compressAll(int first, int end) {
    const Eigen::Vector3d g(0, 0, -1);
    compress(first, end, g);
    std::uniform_real_distribution<double> tilt(0.0, c.max_tilt_deg * M_PI / 180.0), az(0.0, 2.0 * M_PI);
    for (int pass = 0; pass < c.compression_passes; ++pass) {
      const double th = tilt(rng), phi = az(rng);
      const Eigen::Vector3d vn(std::cos(phi), std::sin(phi), 0.0);
      compress(first, end, (std::cos(th) * g + std::sin(th) * vn).normalized());
      compress(first, end, g);  // settle back along gravity after each tilted pass
    }
  }

  GeneratedBed finish(const char* method, std::chrono::steady_clock::time_point start) {
    GeneratedBed b;
    b.method = method;
    b.spheres = spheres;
    b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    b.neighbour_queries = queries;
    double top = c.box_lo.z();
    for (const auto& s : spheres) top = std::max(top, s.position_m.z() + s.radius_m);
    b.bed_height_m = std::max(0.0, top - c.box_lo.z() - 2.0 * c.radius_max_m);
    b.packing_fraction = b.bed_height_m > 0.0 ? slabPackingFraction(spheres, c.box_lo, c.box_hi, c.box_lo.z(),
                                                                    c.box_lo.z() + b.bed_height_m)
                                              : 0.0;
    const double slab = 2.0 * c.radius_max_m;
    for (double z = c.box_lo.z(); z + slab <= top + 1e-12; z += slab)
      b.fraction_by_height.push_back(slabPackingFraction(spheres, c.box_lo, c.box_hi, z, z + slab));
    return b;
  }
};

int targetOrMax(const BedGenerationConfig& c) { return c.target_count > 0 ? c.target_count : 1 << 30; }

}  // namespace

void BedGenerationConfig::validate(const std::string& path, ValidationReport& r) const {
  r.require(box_lo.allFinite() && box_hi.allFinite() && (box_hi.array() > box_lo.array()).all(),
            path + ".box", "lo/hi", "hi > lo");
  r.require(radius_min_m > 0.0 && radius_min_m <= radius_max_m, path + ".radius_min_m", radius_min_m,
            "(0, radius_max_m]");
  r.require(std::isfinite(radius_max_m) && 2.0 * radius_max_m < (box_hi - box_lo).minCoeff(),
            path + ".radius_max_m", radius_max_m, "(0, half the smallest box edge)");
  r.require(target_count >= 0, path + ".target_count", target_count, "[0, inf) (0 = fill)");
  r.require(compression_passes >= 0 && compression_passes <= 100, path + ".compression_passes",
            compression_passes, "[0, 100]");
  r.require(max_tilt_deg >= 0.0 && max_tilt_deg < 90.0, path + ".max_tilt_deg", max_tilt_deg, "[0, 90)");
  r.require(layer_height_m >= 0.0, path + ".layer_height_m", layer_height_m, "[0, inf) (0 = 6 r_max)");
  r.require(loose_fraction > 0.0 && loose_fraction <= 0.4, path + ".loose_fraction", loose_fraction,
            "(0, 0.4]");
  r.require(max_failures >= 1, path + ".max_failures", max_failures, "[1, inf)");
}

namespace {
void check(const BedGenerationConfig& c) {
  ValidationReport r;
  c.validate("bed", r);
  r.throwIfAny();
}
}  // namespace

GeneratedBed generateRandomBed(const BedGenerationConfig& c) {
  check(c);
  const auto start = std::chrono::steady_clock::now();
  Builder b(c);
  b.fillRandom(c.box_lo.z(), c.box_hi.z(), targetOrMax(c));
  return b.finish("random", start);
}

GeneratedBed generateHanFengOwenBed(const BedGenerationConfig& c) {
  check(c);
  const auto start = std::chrono::steady_clock::now();
  Builder b(c);
  const int target = targetOrMax(c);
  b.fillRandom(c.box_lo.z(), c.box_hi.z(), target);
  b.compressAll(0, int(b.spheres.size()));
  // Refill the void on top: insert at the top, drop along gravity until touching.
  int failures = 0;
  double r = b.randomRadius();  // kept until placed (see fillRandom)
  while (failures < c.max_failures && int(b.spheres.size()) < target) {
    std::uniform_real_distribution<double> ux(c.box_lo.x() + r, c.box_hi.x() - r),
        uy(c.box_lo.y() + r, c.box_hi.y() - r);
    const Eigen::Vector3d p(ux(b.rng), uy(b.rng), c.box_hi.z() - r);
    if (b.overlaps(p, r)) {
      ++failures;
      continue;
    }
    b.add(p, r);
    if (c.rolling)
      b.settle(int(b.spheres.size()) - 1);
    else
      b.move(int(b.spheres.size()) - 1, Eigen::Vector3d(0, 0, -1));
    failures = 0;
    r = b.randomRadius();
  }
  return b.finish("han_feng_owen", start);
}

GeneratedBed generateHierarchicalBed(const BedGenerationConfig& c) {
  check(c);
  const auto start = std::chrono::steady_clock::now();
  const int target = targetOrMax(c);
  const double layer = c.layer_height_m > 0.0 ? c.layer_height_m : 6.0 * c.radius_max_m;
  const double bin = 2.0 * c.radius_max_m;
  std::vector<Sphere> all;
  std::vector<int> interface_ids;  // spheres of the layer below that the new layer can touch
  double floor_z = c.box_lo.z();
  long queries = 0;
  std::mt19937_64 rng(c.seed);
  while (int(all.size()) < target && c.box_hi.z() - floor_z >= 2.0 * c.radius_min_m) {
    // A fresh builder per layer: its grid holds only the interface and the new layer.
    BedGenerationConfig lc = c;
    lc.seed = rng();
    Builder b(lc);
    for (int id : interface_ids) b.add(all[id].position_m, all[id].radius_m);
    const int first = int(b.spheres.size());
    const int placed =
        b.fillRandom(floor_z, std::min(c.box_hi.z(), floor_z + layer), target - int(all.size()));
    if (placed == 0) break;
    b.compressAll(first, int(b.spheres.size()));
    queries += b.queries;
    const int base = int(all.size());
    for (int i = first; i < int(b.spheres.size()); ++i) all.push_back(b.spheres[i]);
    // The compressed top: the lowest of the column tops over bins of 2 r_max.
    const int nx = std::max(1, int((c.box_hi.x() - c.box_lo.x()) / bin));
    const int ny = std::max(1, int((c.box_hi.y() - c.box_lo.y()) / bin));
    std::vector<double> column(std::size_t(nx) * ny, floor_z);
    for (const auto& s : b.spheres) {
      const int ix = std::clamp(int((s.position_m.x() - c.box_lo.x()) / bin), 0, nx - 1);
      const int iy = std::clamp(int((s.position_m.y() - c.box_lo.y()) / bin), 0, ny - 1);
      double& top = column[std::size_t(ix) * ny + iy];
      top = std::max(top, s.position_m.z() + s.radius_m);
    }
    const double next =
        std::max(*std::min_element(column.begin(), column.end()), floor_z + 0.5 * c.radius_min_m);
    floor_z = next;
    std::vector<int> next_interface;
    for (int id : interface_ids)
      if (all[id].position_m.z() + all[id].radius_m >= floor_z - 2.0 * c.radius_max_m)
        next_interface.push_back(id);
    for (int id = base; id < int(all.size()); ++id)
      if (all[id].position_m.z() + all[id].radius_m >= floor_z - 2.0 * c.radius_max_m)
        next_interface.push_back(id);
    interface_ids.swap(next_interface);
  }
  Builder result(c);
  result.spheres = all;
  result.queries = queries;
  return result.finish("hierarchical", start);
}

namespace {
struct Method {
  const char* name;
  GeneratedBed (*run)(const BedGenerationConfig&);
};
const Method kMethods[] = {{"random", &generateRandomBed},
                           {"han_feng_owen", &generateHanFengOwenBed},
                           {"hierarchical", &generateHierarchicalBed}};
}  // namespace

std::vector<std::string> bedGenerationMethodNames() {
  std::vector<std::string> names;
  for (const auto& m : kMethods) names.push_back(m.name);
  return names;
}

GeneratedBed generateBed(const std::string& method, const BedGenerationConfig& config) {
  std::string names;
  for (const auto& m : kMethods) {
    if (method == m.name) return m.run(config);
    names += (names.empty() ? "" : ", ") + std::string(m.name);
  }
  throw Error("unknown method '" + method + "' for bed generation (valid: " + names + ")");
}

double slabPackingFraction(const std::vector<Sphere>& spheres, const Eigen::Vector3d& lo,
                           const Eigen::Vector3d& hi, double z0, double z1) {
  if (!(z1 > z0)) return 0.0;
  double solid = 0.0;
  for (const auto& s : spheres) {
    const double c = s.position_m.z(), r = s.radius_m;
    const double a = std::max(z0, c - r), b = std::min(z1, c + r);
    if (b <= a) continue;
    auto prim = [&](double z) { return r * r * z - std::pow(z - c, 3) / 3.0; };
    solid += M_PI * (prim(b) - prim(a));
  }
  return solid / ((hi.x() - lo.x()) * (hi.y() - lo.y()) * (z1 - z0));
}

double maxOverlapFraction(const std::vector<Sphere>& spheres, const Eigen::Vector3d& lo,
                          const Eigen::Vector3d& hi) {
  double worst = 0.0;
  double r_max = 0.0;
  for (const auto& s : spheres) r_max = std::max(r_max, s.radius_m);
  SphereGrid grid(lo, hi, 2.0 * std::max(r_max, 1e-6));
  for (std::size_t i = 0; i < spheres.size(); ++i) grid.insert(int(i), spheres[i].position_m);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const Sphere& s = spheres[i];
    for (int k = 0; k < 3; ++k) {
      worst = std::max(worst, (lo[k] + s.radius_m - s.position_m[k]) / s.radius_m);
      worst = std::max(worst, (s.position_m[k] + s.radius_m - hi[k]) / s.radius_m);
    }
    const Eigen::Vector3d reach = Eigen::Vector3d::Constant(s.radius_m + r_max);
    grid.forEachInBox(s.position_m - reach, s.position_m + reach, [&](int j) {
      if (j <= int(i)) return;
      const double d = (spheres[j].position_m - s.position_m).norm();
      const double overlap = s.radius_m + spheres[j].radius_m - d;
      worst = std::max(worst, overlap / std::min(s.radius_m, spheres[j].radius_m));
    });
  }
  return worst;
}

}  // namespace core
}  // namespace fedem_terramechanics
