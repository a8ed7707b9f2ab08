// An `x y z r` particle file.
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/particle_text.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fedem_fuzz::writeInput(data, size, ".xyzr");
  try {
    fedem_terramechanics::io::readParticleText(path);
  } catch (const fedem_terramechanics::core::Error&) {
  }
  return 0;
}
