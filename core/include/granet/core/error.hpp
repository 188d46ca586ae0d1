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

/// A numerical result that failed its own verification (residual, symmetry), or a dynamics run
/// that blew up (non-finite state, a grain moving more than its radius in one step).
class NumericalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// An output that cannot be written: a missing or read-only directory (found before a long run
/// starts), a failed write or rename (a full disk). The message names the path. Not bad input:
/// the same command succeeds once the file system lets it.
class IoError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A broken invariant of granet itself: a bug, never the user's input.
class InternalError : public std::logic_error {
public:
  using std::logic_error::logic_error;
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

/// Always-on check of an internal invariant (not of input); throws granet::InternalError.
#define GRANET_ASSERT(cond, msg)                                         \
  do {                                                                   \
    if (!(cond)) throw ::granet::InternalError(msg);                     \
  } while (false)

/// Always-on check of a write (open, write, flush, rename); throws granet::IoError.
#define GRANET_CHECK_IO(cond, msg)                                       \
  do {                                                                   \
    if (!(cond)) throw ::granet::IoError(msg);                           \
  } while (false)
