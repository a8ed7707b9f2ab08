// What every command-line tool shares: CLI11 for the arguments, one convention of exit codes
// (0 done, 1 bad input, 2 the run diverged), and checked numbers in comma-separated lists.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fedem_terramechanics/core/error.h"

namespace fedem_terramechanics {
namespace tools {

constexpr int kExitDone = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitDiverged = 2;

/// CLI11's answer to a parse error: help (`--help`) prints and is done; anything else is bad input.
inline int exitForParseError(const CLI::App& app, const CLI::ParseError& e) {
  return app.exit(e) == 0 ? kExitDone : kExitBadInput;
}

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

/// A CLI11 check that each value is a finite number for which accept(v) holds; the message names the
/// value ("'abc' is not a positive number"), and CLI11 prefixes the option.
template <class Accept>
CLI::Validator numberCheck(const char* what, Accept accept) {
  return CLI::Validator(
      [what, accept](std::string& text) -> std::string {
        try {
          parseNumber("", text, what, accept);
        } catch (const core::Error&) {
          return "'" + text + "' is not " + what;
        }
        return std::string();
      },
      what);
}
inline CLI::Validator positive() { return numberCheck("a positive number", positiveNumber); }
inline CLI::Validator number() { return numberCheck("a number", anyNumber); }
inline CLI::Validator wholePositive() { return numberCheck("a positive whole number", positiveWholeNumber); }

}  // namespace tools
}  // namespace fedem_terramechanics

/// Parses the command line into `app`'s options; returns from main with 0 (help) or 1 (bad input).
#define FEDEM_PARSE_ARGS(app, argc, argv)                                \
  do {                                                                   \
    try {                                                                \
      (app).parse((argc), (argv));                                       \
    } catch (const CLI::ParseError& e) {                                 \
      return ::fedem_terramechanics::tools::exitForParseError((app), e); \
    }                                                                    \
  } while (0)
