// What every harness shares: the input written where a reader that takes a path can read it.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fedem_terramechanics/core/error.h"

namespace fedem_fuzz {

/// The input as a file named for this process and `suffix` (kept from input to input, rewritten).
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const char* suffix) {
  const char* tmp = std::getenv("TMPDIR");
  const std::string path =
      std::string(tmp && *tmp ? tmp : "/tmp") + "/fedem_fuzz_" + std::to_string(getpid()) + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

/// Writes the input to a file and reads it with `read(path)`; a refusal (core::Error) is the reader's
/// answer to a bad input, anything else escapes to libFuzzer.
template <typename Read>
int readAsFile(const std::uint8_t* data, std::size_t size, const char* suffix, Read read) {
  const std::string path = writeInput(data, size, suffix);
  try {
    read(path);
  } catch (const fedem_terramechanics::core::Error&) {
  }
  return 0;
}

}  // namespace fedem_fuzz
