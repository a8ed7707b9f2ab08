// A wheel's URDF, its meshes looked for where the input names them (none of a package).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/urdf_wheel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace io = fedem_terramechanics::io;
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    io::wheelFromUrdf(xml, io::UrdfWheelOptions{}, [](const std::string&) { return std::string(); });
  } catch (const fedem_terramechanics::core::Error&) {
  }
  return 0;
}
