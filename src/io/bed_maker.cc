#include "fedem_terramechanics/io/bed_maker.h"

#include <sys/stat.h>

#include <fstream>
#include <memory>

#include "fedem_terramechanics/io/data_paths.h"

namespace fedem_terramechanics {
namespace io {

core::BedDescription BedJob::description() const {
  core::BedDescription extra = {{"generation.method", method},
                                {"generation.count", std::to_string(generation.target_count)},
                                {"generation.seed", std::to_string(generation.seed)},
                                {"generation.radius_min_m", std::to_string(generation.radius_min_m)},
                                {"generation.radius_max_m", std::to_string(generation.radius_max_m)},
                                {"consolidation.max_time_s", std::to_string(consolidation.max_time_s)}};
  if (consolidation.packing_friction >= 0.0)  // (only then, so that the beds made before it keep their hash)
    extra.push_back({"consolidation.packing_friction", std::to_string(consolidation.packing_friction)});
  return core::describeBed(dem, generation.box_lo, generation.box_hi, extra);
}

BedJob bedJobFromScene(const core::SceneConfig& scene, const std::string& where) {
  if (scene.terrain.model != "dem")
    throw core::ConfigError(
        {where + ": terrain.model is '" + scene.terrain.model + "'; a bed belongs to a 'dem' terrain"});
  const core::DemTerrainConfig& t = scene.terrain.dem;
  BedJob job;
  job.generation = t.generationInBin();
  job.dem = core::withoutRunReductions(t.demConfig());  // (a bed does not depend on how its runs are tuned)
  job.consolidation = t.consolidation;
  job.method = t.generation_method;
  job.bin_material = t.bin_material;
  job.bin_contact = t.binContact();
  job.out = t.bed_file.empty() ? std::string() : dataPath(t.bed_file, &packagePathFromEnvironment);
  return job;
}

bool bedUpToDate(const std::string& path, const core::BedDescription& description) {
  std::ifstream probe(path);
  if (!probe.good()) return false;
  try {
    return core::readBedDescription(path) == description;
  } catch (const core::Error&) {
    return false;  // unreadable or of another version: made again
  }
}

MadeBed makeBed(const BedJob& job, const std::function<void(const core::EnergySample&)>& progress,
                const std::function<void(const core::DemSystem&)>& before,
                const std::function<void(const core::DemSystem&)>& after) {
  if (job.out.empty()) throw core::ConfigError({"make_bed: no bed file to write"});
  const core::BedDescription description = job.description();
  const core::GeneratedBed bed = core::generateBed(job.method, job.generation);
  core::DemSystem sys(job.dem);
  sys.addSurface(std::make_shared<core::MeshSurface>(
                     "bin", core::makeOpenBoxMesh(job.generation.box_lo, job.generation.box_hi, 8), 0),
                 job.bin_material, job.bin_contact);
  for (const auto& s : bed.spheres)
    sys.particles().add(s.position_m, s.radius_m, job.dem.particle_material.density_kg_m3);
  if (before) before(sys);
  MadeBed made;
  made.spheres = bed.spheres.size();
  made.generated_packing_fraction = bed.packing_fraction;
  made.generation_s = bed.seconds;
  const std::string& out = job.out;
  for (std::size_t k = out.find('/', 1); k != std::string::npos; k = out.find('/', k + 1))
    mkdir(out.substr(0, k).c_str(), 0755);  // the bed's folders, like mkdir -p
  try {
    made.consolidation = core::consolidate(sys, job.consolidation, progress);
  } catch (const core::SimulationError& e) {
    // Nothing lost: the last good state (the engine restored it) is kept beside the bed, under a name
    // no scene loads by itself.
    const std::string kept = out + ".diverged";
    std::string where;
    try {
      core::saveBed(kept, sys, description);
      where = "; the last good state is in " + kept;
    } catch (const core::Error& w) {
      where = std::string("; the last good state could not be kept: ") + w.what();
    }
    throw core::SimulationError(e.what() + where);
  }
  if (after) after(sys);
  core::saveBed(out, sys, description);
  made.path = out;
  made.hash = core::bedHash(description);
  return made;
}

}  // namespace io
}  // namespace fedem_terramechanics
