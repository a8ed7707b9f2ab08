#include "fedem_terramechanics/core/error.h"

#include <set>

namespace fedem_terramechanics {
namespace core {
namespace {
std::string joinProblems(const std::vector<std::string>& problems) {
  std::string s = problems.size() == 1 ? "1 problem:" : std::to_string(problems.size()) + " problems:";
  for (const auto& p : problems) s += "\n  " + p;
  return s;
}
}  // namespace

ConfigError::ConfigError(const std::vector<std::string>& problems)
    : Error(joinProblems(problems)), problems_(problems) {}

void ValidationReport::requireNames(const std::string& path, const std::vector<std::string>& names,
                                    std::size_t most, const std::string& kind) {
  std::set<std::string> distinct;
  std::string list;
  bool named = !names.empty() && names.size() <= most;
  for (const std::string& name : names) {
    named = named && !name.empty() && distinct.insert(name).second;
    list += (list.empty() ? "'" : ", '") + name + "'";
  }
  require(named, path, "[" + list + "]",
          "1 to " + std::to_string(most) + " distinct, non-empty " + kind + " names");
}

void ValidationReport::throwIfAny() const {
  if (!problems_.empty()) throw ConfigError(problems_);
}

}  // namespace core
}  // namespace fedem_terramechanics
