// A simulation's state file (rig, report, the strip's springs), restored into a wheel on the hard
// strip. As for bed files, the input is the payload, written with a right header and checksum.
#include <memory>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fuzz_input.h"

namespace {
namespace core = fedem_terramechanics::core;
const char* const kFingerprint = "fuzz";

const core::SceneConfig& scene() {
  static const core::SceneConfig s;
  return s;
}
const core::WheelGeometry& wheel() {
  static const core::WheelGeometry w = [] {
    core::WheelGeometry g;
    g.mesh = core::makeCylinderMesh(g.radius_m, g.width_m, 32, 2);
    return g;
  }();
  return w;
}
}  // namespace

// With FEDEM_FUZZ_WRITE_SEED set, writes there the payload of a real state (a wheel that has settled and
// driven a little) for the corpus to start from.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* seed = std::getenv("FEDEM_FUZZ_WRITE_SEED");
  if (!seed || !*seed) return 0;
  core::WheelSimulation sim(scene(), wheel());
  sim.setCommand({2.0, 0.3});
  sim.advanceTo(0.6);
  const std::string path = fedem_fuzz::writeInput(nullptr, 0, ".state");
  core::saveSimulationState(path, sim, kFingerprint);
  const std::vector<char> payload = core::readStateFile(path);
  std::FILE* f = std::fopen(seed, "wb");
  if (!f || std::fwrite(payload.data(), 1, payload.size(), f) != payload.size()) std::abort();
  std::fclose(f);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fedem_fuzz::writeInput(nullptr, 0, ".state");
  try {
    core::WheelSimulation sim(scene(), wheel());
    core::writeStateFile(path, std::vector<char>(data, data + size));
    core::loadSimulationState(path, sim, kFingerprint);
    for (int k = 0; k < 3; ++k) sim.step();
  } catch (const core::Error&) {
  }
  return 0;
}
