// Initial generation of a sand bed (seed section 3.1; docs/model.md): spheres placed without
// overlap in a box, then compressed geometrically (no dynamics) so that consolidation under gravity
// starts from a dense bed.
//
// - random: random sequential placement without overlap (the loose start of both methods).
// - Han, Feng & Owen (2005): each sphere, the one furthest along the compression direction first,
//   moves along it until it touches a neighbour, a wall or the floor (along gravity it then rolls
//   down over its supports until it is held: rolling = true); the first pass along gravity,
//   further passes along V = a V_g + b V_n tilted by up to max_tilt_deg; the void left on top is then
//   refilled by inserting spheres at the top and dropping them until they touch.
// - hierarchical (the seed's method): generate and compress one layer of the box height, take its
//   compressed top as the floor of the next layer's domain, and repeat until no sphere fits; every
//   neighbour query is limited to the current layer and the top of the one below.
// All queries go through a uniform grid (no all-pairs loops). Deterministic for a fixed seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

struct Sphere {
  Eigen::Vector3d position_m;
  double radius_m;
};

struct BedGenerationConfig {
  Eigen::Vector3d box_lo{0.0, 0.0, 0.0};  ///< the bin [m]
  Eigen::Vector3d box_hi{0.3, 0.2, 0.1};
  double radius_min_m = 0.005;  ///< radii uniform in [min, max] (the seed: 5-7 mm)
  double radius_max_m = 0.007;
  unsigned seed = 1;
  int target_count = 0;          ///< stop at this many spheres (0: fill the box)
  int compression_passes = 3;    ///< passes after the first (gravity) one
  double max_tilt_deg = 30.0;    ///< tilt of V = a V_g + b V_n from the vertical
  double layer_height_m = 0.0;   ///< hierarchical: layer domain height (0: 6 r_max)
  double loose_fraction = 0.25;  ///< random placement stops at this packing fraction
  int max_failures = 3000;       ///< consecutive failed placements that end a fill
  /// Gravity passes drop and roll each sphere until three supports, the floor or a wall hold it
  /// (Visscher & Bolsterli); false: it stops at its first contact, as in the plain sweep.
  bool rolling = true;

  void validate(const std::string& path, ValidationReport& report) const;
};

struct GeneratedBed {
  std::string method;
  std::vector<Sphere> spheres;
  double seconds = 0.0;                    ///< wall time of the generation
  double bed_height_m = 0.0;               ///< height of the dense part: highest sphere top - 2 r_max
  double packing_fraction = 0.0;           ///< solid fraction between the floor and bed_height_m
  std::vector<double> fraction_by_height;  ///< in slabs of 2 r_max from the floor
  long neighbour_queries = 0;              ///< spheres examined by sweeps and overlap checks
};

GeneratedBed generateRandomBed(const BedGenerationConfig& config);
GeneratedBed generateHanFengOwenBed(const BedGenerationConfig& config);
GeneratedBed generateHierarchicalBed(const BedGenerationConfig& config);

/// The one table of generation methods chosen by name: "random", "han_feng_owen", "hierarchical".
std::vector<std::string> bedGenerationMethodNames();
/// Runs the named method; an unknown name throws Error listing the valid ones.
GeneratedBed generateBed(const std::string& method, const BedGenerationConfig& config);

/// Solid fraction of the spheres in the horizontal slab [z0, z1] of the box (exact cap volumes).
double slabPackingFraction(const std::vector<Sphere>& spheres, const Eigen::Vector3d& box_lo,
                           const Eigen::Vector3d& box_hi, double z0, double z1);
/// Largest overlap between two spheres or a sphere and the box, as a fraction of the smaller radius.
double maxOverlapFraction(const std::vector<Sphere>& spheres, const Eigen::Vector3d& box_lo,
                          const Eigen::Vector3d& box_hi);

}  // namespace core
}  // namespace fedem_terramechanics
