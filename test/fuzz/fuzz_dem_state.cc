// A bed file (a DEM state with the description of its bed). The input is the file's payload: the
// harness writes it with a right header and checksum, so that the reader's checks of the payload
// itself are what is tried (a file whose checksum fails is refused before them). The bed is asked
// for as the file describes it, so that the state is read whole.
#include "fedem_terramechanics/core/bed/bed_file.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/state_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace core = fedem_terramechanics::core;
  const std::string path = fedem_fuzz::writeInput(nullptr, 0, ".fedembed");
  try {
    core::writeStateFile(path, std::vector<char>(data, data + size));
    core::loadBed(path, core::readBedDescription(path));
  } catch (const core::Error&) {
  }
  return 0;
}
