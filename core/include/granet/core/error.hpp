#pragma once
// Errors of the library. Library code throws; only an application's main() catches, prints
// and exits non-zero (docs/ARCHITECTURE.md, "Errors").
#include <stdexcept>
#include <string>

namespace granet {

/// Bad user input: file contents, parameter ranges, unsupported options. The message names
/// where the problem is ("file:line: field: what is wrong").
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A numerical result that failed its own verification (residual, symmetry).
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Builds the "where: what" prefix used by every input error.
inline std::string located(const std::string& file, long line, const std::string& field) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  if (!field.empty()) where += ": " + field;
  return where;
}

}  // namespace granet

/// Always-on check of user input; throws granet::InputError with the given message.
#define GRANET_REQUIRE(cond, msg)                                        \
  do {                                                                   \
    if (!(cond)) throw ::granet::InputError(msg);                        \
  } while (false)
