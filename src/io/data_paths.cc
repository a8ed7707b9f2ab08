#include "fedem_terramechanics/io/data_paths.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace io {
namespace {

std::string environment(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}

// A path that dataPath() puts under the data directory: not a URI, not absolute.
bool inDataDirectory(const std::string& path) {
  return !path.empty() && path.find("://") == std::string::npos && path[0] != '/';
}

}  // namespace

std::string dataDirectory() {
  const std::string own = environment("FEDEM_DATA_DIR");
  if (!own.empty()) return own;
  const std::string ros_home = environment("ROS_HOME");
  if (!ros_home.empty()) return ros_home + "/fedem_terramechanics";
  const std::string home = environment("HOME");
  if (!home.empty()) return home + "/.ros/fedem_terramechanics";
  throw core::Error("no data directory: set FEDEM_DATA_DIR, ROS_HOME or HOME");
}

std::string dataPath(const std::string& path, const PackageResolver& resolve_package) {
  if (path.empty()) throw core::Error("an empty file path");
  if (path.find("://") != std::string::npos) return resolveMeshPath(path, resolve_package);
  if (path[0] == '/') return path;
  return dataDirectory() + "/" + path;
}

std::string dataPathForWriting(const std::string& path, const PackageResolver& resolve_package) {
  const std::string resolved = dataPath(path, resolve_package);
  if (inDataDirectory(path)) {
    const std::filesystem::path parent = std::filesystem::path(resolved).parent_path();
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
      throw core::Error("cannot make the folder " + parent.string() + " for '" + path + "': " + ec.message());
  }
  return resolved;
}

}  // namespace io
}  // namespace fedem_terramechanics
