// Numbers on the tools' command lines: one value, or a comma-separated list, each item checked, with an
// error naming the option and the item (core::Error, which the tools report and exit 1 on).
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace tools {

inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) out.push_back(item);
  return out;
}

/// `text` as a finite number for which accept(v) holds; otherwise "OPTION: 'TEXT' is not WHAT".
template <class Accept>
double parseNumber(const std::string& option, const std::string& text, const char* what, Accept accept) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v) || !accept(v))
    throw core::Error(option + ": '" + text + "' is not " + what);
  return v;
}

/// A non-empty comma-separated list of such numbers.
template <class Accept>
std::vector<double> parseNumberList(const std::string& option, const std::string& text, const char* what,
                                    Accept accept) {
  std::vector<double> out;
  for (const auto& item : splitList(text)) out.push_back(parseNumber(option, item, what, accept));
  if (out.empty()) throw core::Error(option + " needs at least one value");
  return out;
}

inline bool anyNumber(double) { return true; }
inline bool positiveNumber(double v) { return v > 0.0; }
inline bool positiveWholeNumber(double v) { return v >= 1.0 && v <= 1e9 && v == std::floor(v); }

}  // namespace tools
}  // namespace fedem_terramechanics
