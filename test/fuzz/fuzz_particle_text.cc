// An `x y z r` particle file.
#include "fedem_terramechanics/io/particle_text.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fedem_fuzz::readAsFile(
      data, size, ".xyzr", [](const std::string& path) { fedem_terramechanics::io::readParticleText(path); });
}
