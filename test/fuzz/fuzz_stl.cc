// An STL file, ASCII or binary.
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/stl_reader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fedem_fuzz::writeInput(data, size, ".stl");
  try {
    fedem_terramechanics::io::readStl(path);
  } catch (const fedem_terramechanics::core::Error&) {
  }
  return 0;
}
