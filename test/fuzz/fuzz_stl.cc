// An STL file, ASCII or binary.
#include "fedem_terramechanics/io/stl_reader.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fedem_fuzz::readAsFile(data, size, ".stl",
                                [](const std::string& path) { fedem_terramechanics::io::readStl(path); });
}
