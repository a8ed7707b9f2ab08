#include "fedem_terramechanics/core/engine_build.h"

#ifndef FEDEM_ENGINE_LEVEL
#error "FEDEM_ENGINE_LEVEL names the x86-64 level this copy of the core library is built for"
#endif

namespace fedem_terramechanics {
namespace core {

const char* engineLevel() { return FEDEM_ENGINE_LEVEL; }

const char* enginePath() {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  return FEDEM_ENGINE_LEVEL " (AVX-512)";
#elif defined(__AVX2__) && defined(__FMA__)
  return FEDEM_ENGINE_LEVEL " (AVX2 + FMA)";
#else
  return FEDEM_ENGINE_LEVEL " (scalar)";
#endif
}

}  // namespace core
}  // namespace fedem_terramechanics
