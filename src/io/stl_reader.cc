#include "fedem_terramechanics/io/stl_reader.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/read_file.h"

namespace fedem_terramechanics {
namespace io {
namespace {

// Merges vertices that are bit-identical (STL repeats each vertex per facet).
class VertexMerger {
 public:
  explicit VertexMerger(core::TriangleMesh& m) : m_(m) {}
  int add(const Eigen::Vector3d& v) {
    const auto key = std::make_tuple(v.x(), v.y(), v.z());
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int id = static_cast<int>(m_.vertices.size());
    m_.vertices.push_back(v);
    index_.emplace(key, id);
    return id;
  }

 private:
  core::TriangleMesh& m_;
  std::map<std::tuple<double, double, double>, int> index_;
};

core::TriangleMesh readBinary(const std::string& path, const std::string& data) {
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  const std::size_t need = 84 + std::size_t(n) * 50;
  if (data.size() < need)
    throw core::Error("STL file '" + path + "' is truncated: " + std::to_string(n) + " facets need " +
                      std::to_string(need) + " bytes, the file has " + std::to_string(data.size()));
  core::TriangleMesh m;
  VertexMerger merge(m);
  for (std::uint32_t t = 0; t < n; ++t) {
    const char* f = data.data() + 84 + std::size_t(t) * 50;
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k) {
      float xyz[3];
      std::memcpy(xyz, f + 12 + 12 * k, 12);
      const Eigen::Vector3d v(xyz[0], xyz[1], xyz[2]);
      if (!v.allFinite())
        throw core::Error("STL file '" + path + "': facet " + std::to_string(t) + " is not finite");
      tri[k] = merge.add(v);
    }
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) m.triangles.push_back(tri);
  }
  return m;
}

core::TriangleMesh readAscii(const std::string& path, const std::string& data) {
  std::istringstream in(data);
  core::TriangleMesh m;
  VertexMerger merge(m);
  std::string word;
  std::array<int, 3> tri{};
  int k = 0;
  int line_vertices = 0;
  while (in >> word) {
    if (word == "vertex") {
      double x, y, z;
      if (!(in >> x >> y >> z))
        throw core::Error("STL file '" + path + "': malformed vertex after " + std::to_string(line_vertices) +
                          " vertices");
      ++line_vertices;
      if (k < 3) tri[k] = merge.add({x, y, z});
      ++k;
    } else if (word == "endfacet") {
      if (k != 3)
        throw core::Error("STL file '" + path + "': a facet has " + std::to_string(k) + " vertices, not 3");
      if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) m.triangles.push_back(tri);
      k = 0;
    }
  }
  if (m.triangles.empty()) throw core::Error("STL file '" + path + "' has no facets");
  return m;
}

}  // namespace

core::TriangleMesh readStl(const std::string& path) {
  const std::string data = core::readRegularFile(path, "STL file");
  if (data.size() < 15) throw core::Error("STL file '" + path + "' is too short to be an STL file");
  // ASCII files start with "solid" but some binary exporters write that too: trust the size formula.
  bool binary = true;
  if (data.compare(0, 5, "solid") == 0) {
    std::uint32_t n = 0;
    if (data.size() >= 84) std::memcpy(&n, data.data() + 80, 4);
    binary = data.size() >= 84 && data.size() == 84 + std::size_t(n) * 50;
  } else if (data.size() < 84) {
    throw core::Error("STL file '" + path + "' is truncated: " + std::to_string(data.size()) +
                      " bytes, a binary STL header needs 84");
  }
  core::TriangleMesh m = binary ? readBinary(path, data) : readAscii(path, data);
  m.validate("STL file '" + path + "'");
  return m;
}

void writeBinaryStl(const core::TriangleMesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw core::Error("cannot write STL file '" + path + "'");
  char header[80] = "fedem_terramechanics binary STL";
  out.write(header, 80);
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d normal = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).normalized();
    float f[12] = {float(normal.x()), float(normal.y()), float(normal.z())};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = float(mesh.vertices[t[k]][c]);
    out.write(reinterpret_cast<const char*>(f), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  if (!out) throw core::Error("failed writing STL file '" + path + "'");
}

}  // namespace io
}  // namespace fedem_terramechanics
