// Where the package reads and writes its own files (beds, states, outputs): never into its source
// tree or its install space, but into a directory the user owns.
#pragma once

#include <string>

#include "fedem_terramechanics/io/urdf_wheel.h"

namespace fedem_terramechanics {
namespace io {

/// The package's data directory: $FEDEM_DATA_DIR when set; else $ROS_HOME/fedem_terramechanics; else
/// $HOME/.ros/fedem_terramechanics (ROS's own default for ROS_HOME). Throws core::Error when none of
/// the three is set.
std::string dataDirectory();

/// A file path of a scene or a service request as the package uses it: package:// and file:// URIs
/// resolved (see resolveMeshPath), absolute paths as they are, relative paths under dataDirectory().
/// Throws core::Error naming the path when it cannot be resolved.
std::string dataPath(const std::string& path, const PackageResolver& resolve_package);

/// dataPath() for a file about to be written: a relative path's folders under the data directory are
/// made (an absolute path is the caller's: nothing is made for it). Throws core::Error when they
/// cannot be.
std::string dataPathForWriting(const std::string& path, const PackageResolver& resolve_package);

}  // namespace io
}  // namespace fedem_terramechanics
