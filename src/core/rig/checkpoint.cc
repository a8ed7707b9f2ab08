#include "fedem_terramechanics/core/rig/checkpoint.h"

#include <cmath>
#include <filesystem>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"

namespace fedem_terramechanics {
namespace core {

Checkpointer::Checkpointer(std::string path, double period_s, std::string fingerprint)
    : path_(std::move(path)),
      fingerprint_(std::move(fingerprint)),
      period_s_(period_s),
      last_(std::chrono::steady_clock::now()),
      last_sim_time_s_(NAN) {}

bool Checkpointer::maybeWrite(const WheelSimulation& sim) {
  if (!(period_s_ > 0.0)) return false;
  const std::chrono::duration<double> since = std::chrono::steady_clock::now() - last_;
  return since.count() >= period_s_ && write(sim);
}

bool Checkpointer::write(const WheelSimulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  last_ = t0;  // a failed write waits a period too: a full disk is not retried at every step
  try {
    saveSimulationState(path_, sim, fingerprint_);
  } catch (const Error& e) {
    ++failures_;
    last_error_ = e.what();
    return false;
  }
  last_write_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds_writing_ += last_write_s_;
  ++written_;
  last_sim_time_s_ = sim.state().time_s;
  last_error_.clear();
  return true;
}

bool Checkpointer::resume(WheelSimulation& sim) const {
  std::error_code ec;
  if (!std::filesystem::exists(path_, ec)) return false;
  loadSimulationState(path_, sim, fingerprint_);
  return true;
}

}  // namespace core
}  // namespace fedem_terramechanics
