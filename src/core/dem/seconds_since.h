// Wall time for the engine's per-phase timings (DemTimings).
#pragma once

#include <chrono>

namespace fedem_terramechanics {
namespace core {

inline double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace core
}  // namespace fedem_terramechanics
