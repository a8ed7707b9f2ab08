#include "fedem_terramechanics/vehicle/rover_simulation.h"

#include <cmath>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/Joint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>
#include <dart/utils/urdf/DartLoader.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/wheel_metrics.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"

namespace fedem_terramechanics {
namespace vehicle {

namespace {

// The URDF as a DART skeleton on a floating root, its package:// URIs resolved.
dart::dynamics::SkeletonPtr loadSkeleton(const std::string& xml, const io::PackageResolver& resolve) {
  dart::utils::DartLoader loader;
  std::set<std::string> packages;
  const std::regex uri("package://([^/\"']+)/");
  for (auto m = std::sregex_iterator(xml.begin(), xml.end(), uri); m != std::sregex_iterator(); ++m)
    packages.insert((*m)[1].str());
  for (const std::string& p : packages) {
    const std::string dir = resolve ? resolve(p) : io::packagePathFromEnvironment(p);
    if (dir.empty()) throw core::Error("rover URDF: package '" + p + "' cannot be found");
    loader.addPackageDirectory(p, dir);
  }
  dart::dynamics::SkeletonPtr skel = loader.parseSkeletonString(xml, dart::common::Uri::createFromPath("/"));
  if (!skel) throw core::Error("rover URDF: DART could not build a skeleton from it");
  // The terrain is the only contact: DART's own collision shapes go.
  for (std::size_t k = 0; k < skel->getNumBodyNodes(); ++k)
    skel->getBodyNode(k)->removeAllShapeNodesWith<dart::dynamics::CollisionAspect>();
  return skel;
}
// The chassis carrying a point mass at `xyz` (its frame): its mass, centre of mass and inertia about
// that centre (the parallel axis theorem for both parts).
void addPayload(dart::dynamics::BodyNode& chassis, double mass, const Eigen::Vector3d& xyz) {
  if (!(mass > 0.0)) return;
  dart::dynamics::Inertia in = chassis.getInertia();
  const double m0 = in.getMass(), m = m0 + mass;
  const Eigen::Vector3d c0 = in.getLocalCOM(), c = (m0 * c0 + mass * xyz) / m;
  const auto shifted = [](double k, const Eigen::Vector3d& d) {
    return Eigen::Matrix3d(k * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  in.setMoment(in.getMoment() + shifted(m0, c0 - c) + shifted(mass, xyz - c));
  in.setMass(m);
  in.setLocalCOM(c);
  chassis.setInertia(in);
}

// The link's exchange; a refusal of the wheels' motion (they move too fast, or not finitely: the rover
// is diverging) ends the run as a stop does.
const std::vector<core::TerrainForces>& exchangeWith(TerrainLink& link,
                                                     const std::vector<core::WheelKinematics>& wheels) {
  try {
    return link.exchange(wheels);
  } catch (const core::SimulationError&) {
    throw;
  } catch (const core::Error& e) {
    throw core::SimulationError(std::string("the terrain refused the wheels' motion: ") + e.what());
  }
}
}  // namespace

struct RoverSimulation::Impl {
  core::SceneConfig scene;
  RoverConfig config;
  dart::simulation::WorldPtr world;
  dart::dynamics::SkeletonPtr skel;
  std::vector<io::UrdfWheel> wheels;
  std::vector<dart::dynamics::BodyNode*> bodies;
  std::vector<dart::dynamics::Joint*> joints;
  std::vector<double> speeds;
  double tow_n = 0.0;
  std::unique_ptr<TerrainLink> link;
  std::vector<RoverWheelState> states;
  std::vector<core::WheelKinematics> kinematics;
  double stable_period = 0.0;

  void loadWheels(const std::string& xml, const io::PackageResolver& resolve);
  void linkTerrain(const TerrainLinkFactory& make_link);
  void place();
  void updateKinematics();
  void check(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
};

void RoverSimulation::Impl::loadWheels(const std::string& xml, const io::PackageResolver& resolve) {
  for (const std::string& link : config.wheel_links) {
    io::UrdfWheelOptions opt;
    opt.wheel_link = link;
    opt.wheel_joint = "";  // the joint it hangs from
    wheels.push_back(io::wheelFromUrdf(xml, opt, resolve));
    dart::dynamics::BodyNode* body = skel->getBodyNode(link);
    if (!body || body->getParentJoint()->getNumDofs() != 1)
      throw core::Error("rover URDF wheel link '" + link +
                        "': DART did not make it a body on a one-axis joint");
    bodies.push_back(body);
    joints.push_back(body->getParentJoint());
    joints.back()->setActuatorType(dart::dynamics::Joint::VELOCITY);  // the spin is commanded
  }
  speeds.assign(wheels.size(), 0.0);
  states.resize(wheels.size());
}

void RoverSimulation::Impl::linkTerrain(const TerrainLinkFactory& make_link) {
  const double share = skel->getMass() / double(wheels.size());
  std::vector<LinkedWheel> linked;
  for (std::size_t k = 0; k < wheels.size(); ++k) {
    const io::UrdfWheel& w = wheels[k];
    linked.push_back(
        {config.wheel_links[k],
         {w.geometry, share, core::resolvedProbeRadius(scene, w.geometry, share * core::kGravity_m_s2)},
         w.wheelFrameInLink()});
  }
  link = make_link(linked, config.exchange_period_s);
  if (!link) throw core::Error("rover: no terrain to couple to");
  stable_period = link->stablePeriod();
  if (link->period() > stable_period && !scene.integrator.allow_unstable_time_step) {
    std::ostringstream s;
    s << "rover: the coupling period " << link->period() << " s exceeds the stability limit of the "
      << link->description() << " for wheels carrying " << share << " kg each: largest allowed "
      << stable_period << " s; set integrator.allow_unstable_time_step: true to run past it anyway";
    throw core::ConfigError({s.str()});
  }
  world->setTimeStep(link->period());
}

void RoverSimulation::Impl::updateKinematics() {
  kinematics.resize(bodies.size());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Eigen::Isometry3d link = bodies[k]->getWorldTransform();
    kinematics[k].pose = link;
    kinematics[k].pose.linear() = link.linear() * wheels[k].wheelFrameInLink();
    kinematics[k].linear_velocity = bodies[k]->getLinearVelocity();
    kinematics[k].angular_velocity = bodies[k]->getAngularVelocity();
    RoverWheelState& w = states[k];
    w.kinematics = kinematics[k];
    w.joint_angle_rad = joints[k]->getPosition(0);
    w.joint_velocity_rad_s = joints[k]->getVelocity(0);
    w.spin_rad_s = wheels[k].geometry.joint_axis_sign * w.joint_velocity_rad_s;
    const double along =
        kinematics[k].linear_velocity.dot(core::wheelHeading(kinematics[k].pose.linear()).forward);
    w.slip = core::slipRatio(wheels[k].geometry.radius_m, w.spin_rad_s, along);
  }
}

void RoverSimulation::Impl::place() {
  const Eigen::Isometry3d level = Eigen::Translation3d(config.initial_x_m, config.initial_y_m, 0.0) *
                                  Eigen::AngleAxisd(config.initial_yaw_rad, Eigen::Vector3d::UnitZ());
  dart::dynamics::FreeJoint::setTransformOf(skel->getRootJoint(), level);
  updateKinematics();
  double lift = -INFINITY;  // how far up the chassis must go for every rim to clear its ground
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const Eigen::Vector3d c = kinematics[k].pose.translation();
    const double r = wheels[k].geometry.radius_m;
    const double ground = link->highestPointUnder(c.x(), c.y(), r, 0.5 * wheels[k].geometry.width_m);
    if (!std::isfinite(ground)) {
      std::ostringstream s;
      s << "rover: wheel '" << config.wheel_links[k] << "' starts at (" << c.x() << ", " << c.y()
        << ") m, not over the terrain (rover.initial_x_m, initial_y_m)";
      throw core::ConfigError({s.str()});
    }
    lift = std::max(lift, ground + config.initial_clearance_m - core::lowestRimZ(r, kinematics[k]));
  }
  dart::dynamics::FreeJoint::setTransformOf(skel->getRootJoint(),
                                            Eigen::Translation3d(0.0, 0.0, lift) * level);
  updateKinematics();
}

void RoverSimulation::Impl::check(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  std::ostringstream s;
  s << "rover at t = " << link->time() << " s: ";
  if (!q.allFinite() || !v.allFinite())
    throw core::SimulationError(s.str() + "a non-finite state (diverged)");
  const double speed = skel->getRootBodyNode()->getLinearVelocity().norm();
  if (speed > scene.guards.max_speed_m_s) {
    s << "chassis speed " << speed << " m/s exceeds guards.max_speed_m_s = " << scene.guards.max_speed_m_s;
    throw core::SimulationError(s.str());
  }
}

RoverSimulation::RoverSimulation(const core::SceneConfig& scene, const std::string& urdf_xml,
                                 const RoverConfig& config, const io::PackageResolver& resolve)
    : RoverSimulation(
          scene, urdf_xml, config,
          [&scene](const std::vector<LinkedWheel>& wheels, double period_s) {
            return makeLocalTerrainLink(scene, wheels, period_s);
          },
          resolve) {}

RoverSimulation::RoverSimulation(const core::SceneConfig& scene, const std::string& urdf_xml,
                                 const RoverConfig& config, const TerrainLinkFactory& make_link,
                                 const io::PackageResolver& resolve)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  scene.validate();
  core::ValidationReport report;
  config.validate(report);
  report.throwIfAny();
  m.scene = scene;
  m.config = config;
  m.skel = loadSkeleton(urdf_xml, resolve);
  addPayload(
      *m.skel->getRootBodyNode(), config.payload_kg,
      Eigen::Vector3d(config.payload_xyz_m.at(0), config.payload_xyz_m.at(1), config.payload_xyz_m.at(2)));
  m.world = std::make_shared<dart::simulation::World>();
  m.world->setGravity(Eigen::Vector3d(0.0, 0.0, -core::kGravity_m_s2));
  m.world->addSkeleton(m.skel);
  m.loadWheels(urdf_xml, resolve);
  m.linkTerrain(make_link);
  m.place();
}

RoverSimulation::~RoverSimulation() = default;

void RoverSimulation::step() {
  Impl& m = *impl_;
  const Eigen::VectorXd q0 = m.skel->getPositions(), v0 = m.skel->getVelocities();
  const std::vector<core::TerrainForces>& f = exchangeWith(*m.link, m.kinematics);
  for (std::size_t k = 0; k < m.bodies.size(); ++k) {
    m.bodies[k]->addExtForce(f[k].force_n, Eigen::Vector3d::Zero(), /*isForceLocal=*/false,
                             /*isOffsetLocal=*/true);
    m.bodies[k]->addExtTorque(f[k].torque_nm, /*isLocal=*/false);
    m.joints[k]->setCommand(0, m.wheels[k].geometry.joint_axis_sign * m.speeds[k]);
    m.states[k].forces = f[k];
  }
  if (m.tow_n != 0.0) {
    dart::dynamics::BodyNode* chassis = m.skel->getRootBodyNode();
    Eigen::Vector3d back = -chassis->getWorldTransform().linear().col(0);
    back.z() = 0.0;
    if (back.norm() > 1e-9)
      chassis->addExtForce(m.tow_n * back.normalized(), chassis->getLocalCOM(), /*isForceLocal=*/false,
                           /*isOffsetLocal=*/true);
  }
  m.world->step();  // (and clears the commands and external forces)
  try {
    m.check(m.skel->getPositions(), m.skel->getVelocities());
  } catch (const core::SimulationError&) {
    m.skel->setPositions(q0);
    m.skel->setVelocities(v0);
    throw;
  }
  m.updateKinematics();
}

void RoverSimulation::advanceTo(double time_s) {
  while (time() + 0.5 * period() < time_s) step();
}

void RoverSimulation::setWheelSpeeds(const std::vector<double>& rad_s) {
  Impl& m = *impl_;
  if (rad_s.size() != m.wheels.size()) {
    std::ostringstream s;
    s << "rover: " << rad_s.size() << " wheel speeds for " << m.wheels.size() << " wheels";
    throw core::Error(s.str());
  }
  for (double w : rad_s)
    if (!std::isfinite(w) || std::abs(w) > m.scene.rig.max_angular_velocity_rad_s) {
      std::ostringstream s;
      s << "rover: wheel speed " << w << " rad/s not in [-" << m.scene.rig.max_angular_velocity_rad_s << ", "
        << m.scene.rig.max_angular_velocity_rad_s << "]";
      throw core::Error(s.str());
    }
  m.speeds = rad_s;
}

void RoverSimulation::setTowForce(double newtons) {
  if (!std::isfinite(newtons)) throw core::Error("rover: a tow force that is not finite");
  impl_->tow_n = newtons;
}

double RoverSimulation::time() const { return impl_->link->time(); }
double RoverSimulation::period() const { return impl_->link->period(); }
double RoverSimulation::stablePeriod() const { return impl_->stable_period; }
std::size_t RoverSimulation::wheelCount() const { return impl_->wheels.size(); }
const std::vector<std::string>& RoverSimulation::wheelLinks() const { return impl_->config.wheel_links; }
const std::vector<io::UrdfWheel>& RoverSimulation::wheels() const { return impl_->wheels; }
const std::vector<RoverWheelState>& RoverSimulation::wheelStates() const { return impl_->states; }
double RoverSimulation::mass() const { return impl_->skel->getMass(); }
Eigen::Vector3d RoverSimulation::centreOfMass() const { return impl_->skel->getCOM(); }
std::string RoverSimulation::rootLink() const { return impl_->skel->getRootBodyNode()->getName(); }
Eigen::Isometry3d RoverSimulation::chassisPose() const {
  return impl_->skel->getRootBodyNode()->getWorldTransform();
}
Eigen::Vector3d RoverSimulation::chassisLinearVelocity() const {
  return impl_->skel->getRootBodyNode()->getLinearVelocity();
}
Eigen::Vector3d RoverSimulation::chassisAngularVelocity() const {
  return impl_->skel->getRootBodyNode()->getAngularVelocity();
}
const core::Terrain* RoverSimulation::localTerrain() const { return impl_->link->localTerrain(); }
std::string RoverSimulation::terrainDescription() const { return impl_->link->description(); }

}  // namespace vehicle
}  // namespace fedem_terramechanics
