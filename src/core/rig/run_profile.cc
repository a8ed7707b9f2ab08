#include "fedem_terramechanics/core/rig/run_profile.h"

#include <chrono>
#include <cstdio>

#include "fedem_terramechanics/core/rig/wheel_simulation.h"

namespace fedem_terramechanics {
namespace core {

namespace {
// The terrain's cost fields, in the CSV's order.
constexpr double TerrainCost::*kParts[] = {&TerrainCost::lists_s,     &TerrainCost::active_s,
                                           &TerrainCost::pairs_s,     &TerrainCost::surfaces_s,
                                           &TerrainCost::integrate_s, &TerrainCost::guards_s};
constexpr const char* kPartNames[] = {"lists_s",    "active_s",    "pairs_s",
                                      "surfaces_s", "integrate_s", "guards_s"};

void add(TerrainCost& sum, const TerrainCost& after, const TerrainCost& before) {
  sum.particle_steps += after.particle_steps - before.particle_steps;
  for (auto part : kParts) sum.*part += after.*part - before.*part;
}

void add(StageCost& sum, const StageCost& s) {
  sum.sim_s += s.sim_s;
  sum.wall_s += s.wall_s;
  sum.steps += s.steps;
  add(sum.terrain, s.terrain, TerrainCost{});
}
}  // namespace

const char* runStageName(RunStage stage) {
  switch (stage) {
    case RunStage::kStartUp:
      return "start_up";
    case RunStage::kHardGround:
      return "hard_ground";
    case RunStage::kEntering:
      return "entering";
    case RunStage::kSteady:
      return "steady";
  }
  return "?";
}

RunStage runStageOf(const WheelSimulation& sim) {
  const RigState& s = sim.state();
  if (s.phase != RigPhase::kDriving) return RunStage::kStartUp;
  if (!sim.terrain().softGroundAt(s.x_m, 0.0)) return RunStage::kHardGround;
  return sim.terrain().softGroundAt(s.x_m - sim.wheel().radius_m, 0.0) ? RunStage::kSteady
                                                                        : RunStage::kEntering;
}

void RunProfile::step(WheelSimulation& sim) {
  StageCost& st = stages_[std::size_t(runStageOf(sim))];
  const TerrainCost before = sim.terrain().cost();
  const double t0 = sim.state().time_s;
  const auto w0 = std::chrono::steady_clock::now();
  sim.step();
  st.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  st.sim_s += sim.state().time_s - t0;
  ++st.steps;
  add(st.terrain, sim.terrain().cost(), before);
}

StageCost RunProfile::total() const {
  StageCost sum;
  for (const StageCost& s : stages_) add(sum, s);
  return sum;
}

void RunProfile::writeCsv(std::ostream& out,
                          const std::vector<std::pair<std::string, StageCost>>& more) const {
  out << "stage,sim_s,steps,wall_s,particle_steps,ns_per_particle_step";
  for (const char* name : kPartNames) out << ',' << name;
  out << ",rest_s\n";
  const auto row = [&out](const char* name, const StageCost& s) {
    char line[512];
    const double ns = s.terrain.particle_steps > 0.0 ? 1e9 * s.wall_s / s.terrain.particle_steps : 0.0;
    std::snprintf(line, sizeof line, "%s,%.6f,%lld,%.6f,%.0f,%.3f", name, s.sim_s, (long long)s.steps,
                  s.wall_s, s.terrain.particle_steps, ns);
    out << line;
    double parts = 0.0;
    for (auto part : kParts) {
      std::snprintf(line, sizeof line, ",%.6f", s.terrain.*part);
      out << line;
      parts += s.terrain.*part;
    }
    std::snprintf(line, sizeof line, ",%.6f\n", s.wall_s - parts);
    out << line;
  };
  for (int k = 0; k < kRunStages; ++k) row(runStageName(RunStage(k)), stages_[std::size_t(k)]);
  row("total", total());
  for (const auto& m : more) row(m.first.c_str(), m.second);
}

}  // namespace core
}  // namespace fedem_terramechanics
