// The save_state service's path as its handler takes it: resolved by io::dataPathForWriting (folders
// made under the data directory) and written by saveSimulationState. A path that cannot be written
// (too long, a folder, a file where a folder belongs, a NUL byte) is refused with core::Error. The
// harness keeps the writes inside a data directory of its own: it tries only relative paths, without
// "..", "://" or a leading "/", since an absolute path or a file:// URI names any file of the machine
// (the caller's choice, not the fuzzer's to make).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/io/data_paths.h"

namespace {
namespace core = fedem_terramechanics::core;
namespace io = fedem_terramechanics::io;

std::string dataDir() {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp && *tmp ? tmp : "/tmp") + "/fedem_fuzz_save_" + std::to_string(getpid());
}

const core::WheelSimulation& sim() {
  static const std::unique_ptr<core::WheelSimulation> s = [] {
    core::WheelGeometry g;
    g.mesh = core::makeCylinderMesh(g.radius_m, g.width_m, 16, 2);
    return std::make_unique<core::WheelSimulation>(core::SceneConfig{}, g);
  }();
  return *s;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("FEDEM_DATA_DIR", dataDir().c_str(), 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path(reinterpret_cast<const char*>(data), size);
  if (!path.empty() && path[0] == '/') return 0;
  if (path.find("..") != std::string::npos || path.find("://") != std::string::npos) return 0;
  try {
    const std::string where = io::dataPathForWriting(path, [](const std::string&) { return std::string(); });
    core::saveSimulationState(where, sim(), "fuzz");
  } catch (const core::Error&) {
  }
  std::error_code ec;
  std::filesystem::remove_all(dataDir(), ec);  // (each input from an empty data directory)
  return 0;
}
