#include "fedem_terramechanics/core/error.h"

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

void ValidationReport::throwIfAny() const {
  if (!problems_.empty()) throw ConfigError(problems_);
}

}  // namespace core
}  // namespace fedem_terramechanics
