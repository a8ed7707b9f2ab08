// Error types and the validation report shared by every layer.
#pragma once

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fedem_terramechanics {
namespace core {

/// Any error raised by the library. Never an abort: callers decide what to do.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad configuration or input file; the message lists every problem found, one per line.
class ConfigError : public Error {
 public:
  explicit ConfigError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// The run diverged or left its domain; the simulation keeps its last good state.
class SimulationError : public Error {
 public:
  using Error::Error;
};

/// The two tests most checks pass to ValidationReport::require(): finite and in [lo, hi]; finite and
/// in (0, hi].
inline bool finiteIn(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
inline bool finitePositive(double v, double hi) { return std::isfinite(v) && v > 0.0 && v <= hi; }

/// `message` as said of `what` ("state file 'x': truncated"), unless it already names it (a reader
/// that knows its file says so itself).
inline std::string about(const std::string& what, const std::string& message) {
  return message.compare(0, what.size(), what) == 0 ? message : what + ": " + message;
}

/// Collects validation problems so that all of them are reported at once.
class ValidationReport {
 public:
  /// Records "path = value not in range" when `ok` is false.
  template <typename T>
  void require(bool ok, const std::string& path, const T& value, const std::string& range) {
    if (record_ranges_) ranges_.emplace_back(path, range);
    if (ok) return;
    std::ostringstream s;
    s.precision(10);
    s << path << " = " << value << " not in " << range;
    problems_.push_back(s.str());
  }
  void add(const std::string& problem) { problems_.push_back(problem); }
  /// require() that `names` are 1 to `most` distinct, non-empty names of `kind` ("link"), the value
  /// written as the list ['a', 'b'].
  void requireNames(const std::string& path, const std::vector<std::string>& names, std::size_t most,
                    const std::string& kind);
  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  /// Throws ConfigError listing every problem, if any were recorded.
  void throwIfAny() const;
  /// From now on, every require() also records its path and range (for the configuration reference).
  void recordRanges() { record_ranges_ = true; }
  /// (path, range) of every require() since recordRanges(), in order.
  const std::vector<std::pair<std::string, std::string>>& ranges() const { return ranges_; }

 private:
  std::vector<std::string> problems_;
  bool record_ranges_ = false;
  std::vector<std::pair<std::string, std::string>> ranges_;
};

}  // namespace core
}  // namespace fedem_terramechanics
