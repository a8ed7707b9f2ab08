// Legacy VTK (ASCII POLYDATA) for ParaView: particles as points with radius, velocity and a chosen
// scalar (e.g. vertical displacement); surfaces as triangles.
#pragma once

#include <string>
#include <vector>

#include "fedem_terramechanics/core/dem/particles.h"
#include "fedem_terramechanics/core/geometry/mesh_surface.h"

namespace fedem_terramechanics {
namespace io {

/// `scalar` (one value per particle, may be empty) is written as the point field `scalar_name`.
void writeParticlesVtk(const std::string& path, const core::Particles& p,
                       const std::vector<double>& scalar = {}, const std::string& scalar_name = "value");
/// The surface in its current world pose.
void writeSurfaceVtk(const std::string& path, const core::MeshSurface& surface);

}  // namespace io
}  // namespace fedem_terramechanics
