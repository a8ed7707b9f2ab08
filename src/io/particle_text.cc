#include "fedem_terramechanics/io/particle_text.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/read_file.h"

namespace fedem_terramechanics {
namespace io {

std::vector<SphereRecord> readParticleText(const std::string& path) {
  core::requireRegularFile(path, "particle file");
  std::ifstream in(path);
  if (!in) throw core::Error("cannot open particle file '" + path + "'");
  std::vector<SphereRecord> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    double v[4];
    for (int k = 0; k < 4; ++k)
      if (!(s >> v[k]))
        throw core::Error(path + ":" + std::to_string(line_no) + ": expected 'x y z radius', got '" + line +
                          "'");
    std::string extra;
    if (s >> extra)
      throw core::Error(path + ":" + std::to_string(line_no) + ": more than 4 values ('" + extra + "')");
    for (double x : v)
      if (!std::isfinite(x)) throw core::Error(path + ":" + std::to_string(line_no) + ": non-finite value");
    if (!(v[3] > 0.0)) throw core::Error(path + ":" + std::to_string(line_no) + ": radius must be positive");
    out.push_back({Eigen::Vector3d(v[0], v[1], v[2]), v[3]});
  }
  if (out.empty()) throw core::Error("particle file '" + path + "' holds no spheres");
  return out;
}

void writeParticleText(const std::string& path, const std::vector<SphereRecord>& spheres) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw core::Error("cannot write particle file '" + tmp + "'");
    out << "# x y z radius [m], " << spheres.size() << " spheres\n";
    char buf[128];
    for (const auto& s : spheres) {
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g\n", s.position_m.x(), s.position_m.y(),
                    s.position_m.z(), s.radius_m);
      out << buf;
    }
    if (!out) throw core::Error("failed writing particle file '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw core::Error("cannot move '" + tmp + "' to '" + path + "'");
}

}  // namespace io
}  // namespace fedem_terramechanics
