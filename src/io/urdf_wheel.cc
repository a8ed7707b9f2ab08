#include "fedem_terramechanics/io/urdf_wheel.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/stl_reader.h"

namespace fedem_terramechanics {
namespace io {
namespace {

// The XML parser under urdfdom (TinyXML) takes a byte that starts a multi-byte UTF-8 character for the
// whole character and steps over the bytes that should follow it, past the end of the text when they
// are missing: a URDF is checked to be well-formed UTF-8 before it is parsed.
void requireUtf8(const std::string& xml) {
  int line = 1;
  for (std::size_t i = 0; i < xml.size();) {
    const unsigned char c = static_cast<unsigned char>(xml[i]);
    const int length = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = length > 0 && i + std::size_t(length) <= xml.size();
    for (int k = 1; ok && k < length; ++k) ok = (static_cast<unsigned char>(xml[i + k]) >> 6) == 0x2;
    if (!ok)
      throw core::Error("malformed URDF: not UTF-8 text (byte " + std::to_string(i) + ", line " +
                        std::to_string(line) + ")");
    line += c == '\n';
    i += std::size_t(length);
  }
}

// Collects what urdfdom reports through console_bridge while it parses, for our own message.
class CaptureOutput : public console_bridge::OutputHandler {
 public:
  CaptureOutput() { console_bridge::useOutputHandler(this); }
  ~CaptureOutput() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

Eigen::Quaterniond toEigen(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized();
}
Eigen::Vector3d toEigen(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

[[noreturn]] void fail(const std::string& link, const std::string& what) {
  throw core::Error("URDF wheel link '" + link + "': " + what);
}

}  // namespace

std::string resolveMeshPath(const std::string& uri, const PackageResolver& resolve) {
  const std::string pkg_prefix = "package://";
  const std::string file_prefix = "file://";
  if (uri.compare(0, pkg_prefix.size(), pkg_prefix) == 0) {
    const std::string rest = uri.substr(pkg_prefix.size());
    const auto slash = rest.find('/');
    if (slash == std::string::npos || slash == 0) throw core::Error("mesh URI '" + uri + "' names no file");
    const std::string package = rest.substr(0, slash);
    const std::string dir = resolve ? resolve(package) : std::string();
    if (dir.empty()) throw core::Error("mesh URI '" + uri + "': package '" + package + "' not found");
    return dir + rest.substr(slash);
  }
  if (uri.compare(0, file_prefix.size(), file_prefix) == 0) return uri.substr(file_prefix.size());
  if (uri.find("://") != std::string::npos) throw core::Error("mesh URI '" + uri + "': unsupported scheme");
  return uri;
}

std::string packagePathFromEnvironment(const std::string& package) {
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return "";
  auto isPackage = [&](const std::string& dir) {
    std::ifstream in(dir + "/package.xml");
    if (!in) return false;
    std::stringstream s;
    s << in.rdbuf();
    return s.str().find("<name>" + package + "</name>") != std::string::npos;
  };
  std::stringstream paths(env);
  std::string entry;
  while (std::getline(paths, entry, ':')) {
    if (entry.empty()) continue;
    if (isPackage(entry)) return entry;
    if (isPackage(entry + "/" + package)) return entry + "/" + package;
  }
  return "";
}

UrdfWheel wheelFromUrdf(const std::string& xml, const UrdfWheelOptions& opt, const PackageResolver& resolve) {
  const std::string& ln = opt.wheel_link;
  urdf::ModelInterfaceSharedPtr model;
  requireUtf8(xml);
  {
    CaptureOutput capture;
    model = urdf::parseURDF(xml);
    if (!model)
      throw core::Error("malformed URDF" + (capture.text().empty() ? std::string() : ": " + capture.text()));
  }
  urdf::LinkConstSharedPtr link = model->getLink(ln);
  if (!link) {
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    std::string names;
    for (const auto& l : links) names += (names.empty() ? "" : ", ") + l->name;
    fail(ln, "no such link in robot '" + model->getName() + "' (links: " + names + ")");
  }
  urdf::JointConstSharedPtr joint = opt.wheel_joint.empty() ? urdf::JointConstSharedPtr(link->parent_joint)
                                                            : model->getJoint(opt.wheel_joint);
  if (!joint && opt.wheel_joint.empty()) fail(ln, "is the root link: no joint drives it");
  if (!joint) fail(ln, "no joint named '" + opt.wheel_joint + "'");
  if (joint->child_link_name != ln)
    fail(ln, "joint '" + joint->name + "' moves link '" + joint->child_link_name + "', not the wheel");
  if (joint->type != urdf::Joint::CONTINUOUS && joint->type != urdf::Joint::REVOLUTE)
    fail(ln, "joint '" + joint->name + "' must be continuous or revolute to drive a wheel");

  // The wheel frame has the parent's orientation at zero joint angle; the axle must be its y axis.
  const Eigen::Quaterniond joint_rot = toEigen(joint->parent_to_joint_origin_transform.rotation);
  const Eigen::Vector3d axis_link = toEigen(joint->axis);
  if (axis_link.norm() < 1e-9) fail(ln, "joint '" + joint->name + "' has a zero axis");
  const Eigen::Vector3d axis_parent = joint_rot * axis_link.normalized();
  if (std::abs(std::abs(axis_parent.y()) - 1.0) > 1e-6) {
    std::ostringstream s;
    s << "joint '" << joint->name << "' axis is (" << axis_parent.transpose()
      << ") in the parent frame; the rig needs the axle along y (REP 103: x forward, z up)";
    fail(ln, s.str());
  }
  core::WheelGeometry w;
  w.link_name = ln;
  w.joint_axis_sign = axis_parent.y() > 0.0 ? 1.0 : -1.0;

  if (!link->inertial) fail(ln, "no <inertial> (mass and inertia are needed)");
  w.mass_kg = link->inertial->mass;
  if (!(w.mass_kg > 0.0) || !std::isfinite(w.mass_kg)) fail(ln, "<inertial> mass must be positive");
  Eigen::Matrix3d inertia;
  const auto& in = *link->inertial;
  inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d r_in = (joint_rot * toEigen(in.origin.rotation)).toRotationMatrix();
  w.inertia_diagonal_kg_m2 = (r_in * inertia * r_in.transpose()).diagonal();
  if (!(w.inertia_diagonal_kg_m2.array() > 0.0).all())
    fail(ln, "<inertial> ixx, iyy and izz must be positive");

  urdf::CollisionSharedPtr col = link->collision;
  if (!col && !link->collision_array.empty()) col = link->collision_array.front();
  if (!col || !col->geometry) fail(ln, "no <collision> geometry");
  const Eigen::Quaterniond col_rot = joint_rot * toEigen(col->origin.rotation);  // collision -> wheel frame
  const Eigen::Vector3d col_pos = joint_rot * toEigen(col->origin.position);

  if (col->geometry->type == urdf::Geometry::CYLINDER) {
    const auto& cyl = static_cast<const urdf::Cylinder&>(*col->geometry);
    if (!(cyl.radius > 0.0) || !(cyl.length > 0.0) || !std::isfinite(cyl.radius) ||
        !std::isfinite(cyl.length))
      fail(ln, "collision cylinder needs a positive radius and length");
    const Eigen::Vector3d cyl_axis = col_rot * Eigen::Vector3d::UnitZ();
    if (std::abs(std::abs(cyl_axis.y()) - 1.0) > 1e-6)
      fail(ln, "collision cylinder axis is not the joint axis (rotate the cylinder so its z is the axle)");
    if (std::hypot(col_pos.x(), col_pos.z()) > 1e-9)
      fail(ln, "collision cylinder is not centred on the axle");
    w.radius_m = cyl.radius;
    w.width_m = cyl.length;
    w.mesh = core::makeCylinderMesh(cyl.radius, cyl.length, opt.cylinder_segments_around,
                                    opt.cylinder_segments_across);
    for (auto& v : w.mesh.vertices) v.y() += col_pos.y();
    w.from_mesh = false;
  } else if (col->geometry->type == urdf::Geometry::MESH) {
    const auto& mesh = static_cast<const urdf::Mesh&>(*col->geometry);
    std::string path;
    try {
      path = resolveMeshPath(mesh.filename, resolve);
      w.mesh = readStl(path);
    } catch (const core::Error& e) {
      fail(ln, std::string("collision mesh cannot be read: ") + e.what());
    }
    const Eigen::Vector3d scale = toEigen(mesh.scale);
    if (!(scale.array() > 0.0).all()) fail(ln, "collision mesh scale must be positive");
    double rmax = 0.0, ylo = INFINITY, yhi = -INFINITY;
    for (auto& v : w.mesh.vertices) {
      v = col_rot * v.cwiseProduct(scale) + col_pos;
      rmax = std::max(rmax, std::hypot(v.x(), v.z()));
      ylo = std::min(ylo, v.y());
      yhi = std::max(yhi, v.y());
    }
    w.radius_m = rmax;
    w.width_m = yhi - ylo;
    w.from_mesh = true;
    if (!(w.radius_m > 0.0) || !(w.width_m > 0.0)) fail(ln, "collision mesh '" + path + "' has no extent");
  } else {
    fail(ln, "collision geometry must be a cylinder or a mesh (box and sphere are not wheels)");
  }
  w.validate();
  UrdfWheel out;
  out.geometry = w;
  out.parent_link = joint->parent_link_name;
  out.joint_name = joint->name;
  out.joint_origin =
      Eigen::Translation3d(toEigen(joint->parent_to_joint_origin_transform.position)) * joint_rot;
  out.joint_axis = axis_link.normalized();
  return out;
}

}  // namespace io
}  // namespace fedem_terramechanics
