// Parameters of the FE-DEM terrain (the sand bin): the bed file, the bin, the sand and its contacts.
#pragma once

#include <Eigen/Core>
#include <string>

#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation_config.h"
#include "fedem_terramechanics/core/contact/contact_params.h"
#include "fedem_terramechanics/core/contact/material.h"
#include "fedem_terramechanics/core/dem/dem_config.h"

namespace fedem_terramechanics {
namespace core {

/// A reduction: only the sand within [x - behind_m, x + ahead_m] of the wheel centre moves; the rest
/// is frozen (DemSystem::setActiveRegion). Its error is measured by running the pass again with the
/// region doubled (docs/validation.md).
struct ActiveRegionConfig {
  bool enabled = false;
  double behind_m = 0.2;  ///< [m]
  double ahead_m = 0.3;   ///< [m]
};

struct DemTerrainConfig {
  std::string bed_file;                       ///< made by make_bed for this bin and sand
  Eigen::Vector3d bin_lo{0.5, -0.24, -0.28};  ///< the soil bin (open top) [m]
  Eigen::Vector3d bin_hi{2.0, 0.24, 0.0};
  DemConfig dem;                               ///< sand material, sand-sand contact, step, guards
  Material bin_material{7.5e10, 0.3, 2400.0};  ///< seed Table 1, soil bin
  /// Soil-bin and wheel-sand contacts, seed Table 2 (rates 50/45 and 40/35 1/s, friction 0.3 and 0.4).
  ContactPairParams bin_contact{0.3, 0.0, DampingModel::kMassProportionalRate, 0.5, 50.0, 45.0};
  ContactPairParams wheel_contact{0.4, 0.0, DampingModel::kMassProportionalRate, 0.5, 40.0, 35.0};
  /// Place the hard strip's top at the consolidated bed's surface (as an experimenter levels the sand
  /// with the track), so the wheel meets no step; false keeps terrain.rigid.surface_z_m.
  bool level_strip_with_bed = true;
  ActiveRegionConfig active_region;
  /// How make_bed makes the bed for this bin (the box is the bin; box_lo/box_hi are ignored).
  std::string generation_method = "hierarchical";  ///< hierarchical | han_feng_owen | random
  BedGenerationConfig generation;
  ConsolidationConfig consolidation;
  /// A reduction: coarse graining by a factor f >= 1. The spheres are f times the generation's radii
  /// (f^-3 as many in the bin) with the same E, nu, density, friction, rolling friction and restitution,
  /// which keeps a Hertz contact's stress and strain (overlap / radius) under a given bulk stress; a
  /// mass-proportional damping rate [1/s] is divided by f because the contact time grows with f. The
  /// time step may grow with f too (the set-up check says by how much); it is not changed here.
  double coarse_grain = 1.0;

  /// The generation settings with the box set to the bin and the radii coarse-grained.
  BedGenerationConfig generationInBin() const {
    BedGenerationConfig g = generation;
    g.box_lo = bin_lo;
    g.box_hi = bin_hi;
    g.radius_min_m *= coarse_grain;
    g.radius_max_m *= coarse_grain;
    return g;
  }
  /// The DEM settings, the soil-bin contact and the wheel-sand contact with coarse graining applied;
  /// the engine is built from these, never from the raw fields.
  DemConfig demConfig() const;
  ContactPairParams binContact() const;
  ContactPairParams wheelContact() const;
  void validate(const std::string& path, ValidationReport& report) const;
};

}  // namespace core
}  // namespace fedem_terramechanics
