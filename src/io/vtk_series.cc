#include "fedem_terramechanics/io/vtk_series.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <fstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/vtk_writer.h"

namespace fedem_terramechanics {
namespace io {

VtkSeries::VtkSeries(std::string directory, int interval_steps)
    : dir_(std::move(directory)), interval_(interval_steps) {
  if (interval_ < 1) throw core::Error("VTK interval must be at least one step");
  if (mkdir(dir_.c_str(), 0755) != 0 && errno != EEXIST)
    throw core::Error("cannot create VTK directory '" + dir_ + "'");
}

bool VtkSeries::maybeWrite(const core::DemSystem& dem) {
  if (dem.stepCount() % interval_ != 0) return false;
  write(dem);
  return true;
}

void VtkSeries::write(const core::DemSystem& dem) {
  const core::Particles& p = dem.particles();
  if (z0_.empty()) {
    std::uint32_t max_id = 0;
    for (auto id : p.id) max_id = std::max(max_id, id);
    z0_.assign(std::size_t(max_id) + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) z0_[p.id[i]] = p.position[i].z();
  }
  std::vector<double> dz(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] < z0_.size()) dz[i] = p.position[i].z() - z0_[p.id[i]];
  const int frame = frames();
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06d.vtk", frame);
  writeParticlesVtk(dir_ + "/" + name, p, dz, "vertical_displacement_m");
  for (int s = 0; s < dem.surfaceCount(); ++s) {
    std::snprintf(name, sizeof name, "surface%d_%06d.vtk", s, frame);
    writeSurfaceVtk(dir_ + "/" + name, *dem.surface(s).surface);
  }
  times_.push_back(dem.time());
  std::ofstream pvd(dir_ + "/series.pvd");
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int f = 0; f < frames(); ++f) {
    std::snprintf(name, sizeof name, "particles_%06d.vtk", f);
    pvd << "  <DataSet timestep=\"" << times_[f] << "\" part=\"0\" file=\"" << name << "\"/>\n";
    for (int s = 0; s < dem.surfaceCount(); ++s) {
      std::snprintf(name, sizeof name, "surface%d_%06d.vtk", s, f);
      pvd << "  <DataSet timestep=\"" << times_[f] << "\" part=\"" << s + 1 << "\" file=\"" << name
          << "\"/>\n";
    }
  }
  pvd << "</Collection>\n</VTKFile>\n";
  if (!pvd) throw core::Error("cannot write '" + dir_ + "/series.pvd'");
}

}  // namespace io
}  // namespace fedem_terramechanics
