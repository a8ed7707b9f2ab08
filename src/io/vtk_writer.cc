#include "fedem_terramechanics/io/vtk_writer.h"

#include <cstdio>
#include <fstream>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace io {
namespace {
std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw core::Error("cannot write VTK file '" + path + "'");
  out.precision(9);
  return out;
}
}  // namespace

void writeParticlesVtk(const std::string& path, const core::Particles& p, const std::vector<double>& scalar,
                       const std::string& name) {
  if (!scalar.empty() && scalar.size() != p.size())
    throw core::Error("VTK '" + path + "': " + std::to_string(scalar.size()) + " scalar values for " +
                      std::to_string(p.size()) + " particles");
  std::ofstream out = open(path);
  out << "# vtk DataFile Version 3.0\nfedem_terramechanics particles\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << p.size() << " double\n";
  for (const auto& x : p.position) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  out << "VERTICES " << p.size() << ' ' << 2 * p.size() << '\n';
  for (std::size_t i = 0; i < p.size(); ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << p.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (double r : p.radius) out << r << '\n';
  out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (auto id : p.id) out << id << '\n';
  if (!scalar.empty()) {
    out << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
    for (double s : scalar) out << s << '\n';
  }
  out << "VECTORS velocity double\n";
  for (const auto& v : p.velocity) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  if (!out) throw core::Error("failed writing VTK file '" + path + "'");
}

void writeSurfaceVtk(const std::string& path, const core::MeshSurface& surface) {
  const core::TriangleMesh& m = surface.mesh();
  std::ofstream out = open(path);
  out << "# vtk DataFile Version 3.0\nfedem_terramechanics surface " << surface.name()
      << "\nASCII\nDATASET POLYDATA\n";
  out << "POINTS " << m.vertices.size() << " double\n";
  for (const auto& v : m.vertices) {
    const Eigen::Vector3d w = surface.pose() * v;
    out << w.x() << ' ' << w.y() << ' ' << w.z() << '\n';
  }
  out << "POLYGONS " << m.size() << ' ' << 4 * m.size() << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  if (!out) throw core::Error("failed writing VTK file '" + path + "'");
}

}  // namespace io
}  // namespace fedem_terramechanics
