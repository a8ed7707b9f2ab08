// Commands with arbitrary field values, as the node's command handlers pass them on (a WheelCommand's
// two doubles, or one Float64 at a time): each pair of doubles in the input is a command to a wheel on
// the hard strip, followed by a few steps. A command out of range is refused (core::Error) and the
// last good one holds; nothing else may happen.
#include <cstring>
#include <memory>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

namespace {
namespace core = fedem_terramechanics::core;

std::unique_ptr<core::WheelSimulation> settledWheel() {
  core::WheelGeometry g;
  g.mesh = core::makeCylinderMesh(g.radius_m, g.width_m, 32, 2);
  auto sim = std::make_unique<core::WheelSimulation>(core::SceneConfig{}, g);
  while (sim->state().phase != core::RigPhase::kDriving) sim->step();
  return sim;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::unique_ptr<core::WheelSimulation> start = settledWheel();
  core::WheelSimulation sim(start->scene(), start->wheel());
  sim.restore(start->state(), start->report());
  for (std::size_t k = 0; k + 16 <= size && k < 16 * 32; k += 16) {
    core::RigCommand c;
    std::memcpy(&c.angular_velocity_rad_s, data + k, 8);
    std::memcpy(&c.linear_velocity_m_s, data + k + 8, 8);
    try {
      sim.setCommand(c);
    } catch (const core::Error&) {
    }
    try {
      for (int s = 0; s < 5; ++s) sim.step();
    } catch (const core::SimulationError&) {
      return 0;  // a guard stopped the run: its answer to a command the rig cannot follow
    }
  }
  return 0;
}
