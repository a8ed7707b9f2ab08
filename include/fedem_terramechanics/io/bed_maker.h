// Making a sand bed: generation in the bin, consolidation under gravity, the bed file written - the
// work behind the make_bed executable and the bed_maker node's service, from a scene's terrain.dem or
// from explicit settings.
#pragma once

#include <functional>
#include <string>

#include "fedem_terramechanics/core/bed/bed_file.h"
#include "fedem_terramechanics/core/bed/bed_generation.h"
#include "fedem_terramechanics/core/bed/consolidation.h"
#include "fedem_terramechanics/core/rig/scene_config.h"

namespace fedem_terramechanics {
namespace io {

/// Everything that shapes a bed (its description and hash come from these) and where it goes.
struct BedJob {
  core::BedGenerationConfig generation;
  core::DemConfig dem;
  core::ConsolidationConfig consolidation;
  std::string method = "hierarchical";
  core::Material bin_material{7.5e10, 0.3, 2400.0};
  core::ContactPairParams bin_contact;
  std::string out;  ///< bed file path (may be empty: the caller's cache names it)

  /// The values written into the bed file and hashed; a bed is up to date when its equal these.
  core::BedDescription description() const;
};

/// The job of a scene whose terrain is a DEM bed; the bed file is its terrain.dem.bed_file as
/// dataPath() resolves it (package:// through ROS_PACKAGE_PATH, relative paths under the data
/// directory). Throws ConfigError for any other terrain.
BedJob bedJobFromScene(const core::SceneConfig& scene, const std::string& where);

/// True when `path` holds a readable bed with exactly `description`.
bool bedUpToDate(const std::string& path, const core::BedDescription& description);

struct MadeBed {
  std::size_t spheres = 0;
  double generated_packing_fraction = 0.0, generation_s = 0.0;
  core::ConsolidationResult consolidation;
  std::string path, hash;
};

/// Generates, consolidates (progress as in core::consolidate) and writes job.out atomically, creating
/// its folders. `before`/`after` (optional) see the system before and after consolidation (VTK frames).
/// Throws ConfigError for bad settings; SimulationError when consolidation diverges, the bed file not
/// written but the last good state kept in `job.out + ".diverged"` (a bed file; the message says so).
MadeBed makeBed(const BedJob& job, const std::function<void(const core::EnergySample&)>& progress = {},
                const std::function<void(const core::DemSystem&)>& before = {},
                const std::function<void(const core::DemSystem&)>& after = {});

}  // namespace io
}  // namespace fedem_terramechanics
