#include "fedem_terramechanics/core/read_file.h"

#include <sys/stat.h>

#include <fstream>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace core {

void requireRegularFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw Error(what + " '" + path + "' is not a regular file (" +
                (S_ISDIR(st.st_mode)    ? "a folder"
                 : S_ISFIFO(st.st_mode) ? "a pipe"
                                        : "a device or socket") +
                ")");
}

std::string readRegularFile(const std::string& path, const std::string& what) {
  requireRegularFile(path, what);
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error("cannot open " + what + " '" + path + "'");
  const std::streamoff size = in.tellg();
  std::string data(size > 0 ? std::size_t(size) : 0, '\0');
  in.seekg(0);
  if (size < 0 || !in.read(data.data(), std::streamsize(data.size())))
    throw Error("cannot read " + what + " '" + path + "' whole");
  return data;
}

}  // namespace core
}  // namespace fedem_terramechanics
