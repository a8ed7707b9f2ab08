#include "fedem_terramechanics/core/rig/state_file.h"

#include <cmath>
#include <limits>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

namespace fedem_terramechanics {
namespace core {

namespace {
constexpr const char* kKind = "wheel_simulation";

void writeRig(ByteWriter& w, const RigState& s) {
  w.i64(s.step);
  for (double v : {s.time_s, s.x_m, s.z_m, s.vx_m_s, s.vz_m_s, s.spin_angle_rad, s.omega_rad_s,
                   s.phase_start_s, s.command.angular_velocity_rad_s, s.command.linear_velocity_m_s})
    w.f64(v);
  w.u64(static_cast<std::uint64_t>(s.phase));
}

RigPhase readPhase(ByteReader& r) {
  const std::uint64_t phase = r.u64();
  if (phase > 2) throw Error("invalid rig phase " + std::to_string(phase));
  return static_cast<RigPhase>(phase);
}

RigState readRig(ByteReader& r) {
  RigState s;
  s.step = r.i64();
  for (double* f : {&s.time_s, &s.x_m, &s.z_m, &s.vx_m_s, &s.vz_m_s, &s.spin_angle_rad, &s.omega_rad_s,
                    &s.phase_start_s, &s.command.angular_velocity_rad_s, &s.command.linear_velocity_m_s}) {
    *f = r.f64();
    if (!std::isfinite(*f)) throw Error("a rig state value is not finite");
  }
  s.phase = readPhase(r);
  return s;
}

// The report the node publishes, so that a restored run publishes at once what the run it continues
// published at that instant.
void writeReport(ByteWriter& w, const WheelReport& p) {
  for (double v : {p.time_s, p.slip, p.omega_rad_s, p.v_m_s, p.drawbar_pull_n, p.gross_traction_n,
                   p.resistance_n, p.normal_force_n, p.driving_torque_nm, p.sinkage_m})
    w.f64(v);
  w.u64(static_cast<std::uint64_t>(p.phase));
  w.i64(p.contacts);
  for (const Eigen::Vector3d* v : {&p.position_m, &p.force_n, &p.torque_nm}) w.vec3(*v);
}

WheelReport readReport(ByteReader& r) {
  WheelReport p;
  for (double* f : {&p.time_s, &p.slip, &p.omega_rad_s, &p.v_m_s, &p.drawbar_pull_n, &p.gross_traction_n,
                    &p.resistance_n, &p.normal_force_n, &p.driving_torque_nm, &p.sinkage_m})
    *f = r.f64();  // (not checked finite: the slip of a wheel at rest is NaN)
  p.phase = readPhase(r);
  const std::int64_t contacts = r.i64();
  if (contacts < 0 || contacts > std::numeric_limits<int>::max())
    throw Error("invalid contact count " + std::to_string(contacts));
  p.contacts = int(contacts);
  for (Eigen::Vector3d* v : {&p.position_m, &p.force_n, &p.torque_nm}) *v = r.vec3();
  return p;
}

// The whole simulation from a payload (after its kind and fingerprint).
void readSimulation(ByteReader& r, WheelSimulation& sim) {
  const std::string model = r.str();
  if (model != sim.terrain().modelName())
    throw Error("holds a '" + model + "' terrain, this scene's is '" + sim.terrain().modelName() + "'");
  const RigState rig = readRig(r);
  const WheelReport report = readReport(r);
  sim.terrain().restoreState(r);
  if (!r.atEnd()) throw Error("trailing data");
  sim.restore(rig, report);
}
}  // namespace

std::vector<char> simulationPayload(const WheelSimulation& sim, const std::string& fingerprint) {
  ByteWriter w;
  w.str(kKind);
  w.str(fingerprint);
  w.str(sim.terrain().modelName());
  writeRig(w, sim.state());
  writeReport(w, sim.report());
  sim.terrain().saveState(w);
  return w.bytes();
}

void saveSimulationState(const std::string& path, const WheelSimulation& sim,
                         const std::string& fingerprint) {
  writeStateFile(path, simulationPayload(sim, fingerprint));
}

void loadSimulationState(const std::string& path, WheelSimulation& sim, const std::string& fingerprint) {
  const std::string what = "state file '" + path + "'";
  const std::vector<char> payload = readStateFile(path);
  ByteReader r(payload, what);
  if (r.str() != kKind) throw Error(what + " does not hold a wheel simulation's state");
  if (r.str() != fingerprint)
    throw Error(what + " was made with another scene (its parameters differ from this one's)");
  // A file that fails half-way must not leave the simulation half restored: it goes back as it was.
  const std::vector<char> before = simulationPayload(sim, fingerprint);
  try {
    readSimulation(r, sim);
  } catch (const Error& e) {
    ByteReader back(before, "the state before the restore");
    back.str();
    back.str();
    readSimulation(back, sim);
    throw Error(about(what, e.what()));
  }
}

}  // namespace core
}  // namespace fedem_terramechanics
