#pragma once
/// \file
/// Error types of stiffx and the two tiers of checks.
///
/// Tier 1: `STIFFX_ASSERT` — debug-only, for internal invariants.
/// Tier 2: `STIFFX_CHECK(cond, Type, stream-expr)` — always on; throws `Type` with a streamed
///         message. Used for every input, file and solver result.
/// The library never prints and never exits; `main` catches `stiffx::Error`.
#include <cassert>
#include <sstream>
#include <stdexcept>
#include <string>

namespace stiffx {

/// Base of every stiffx error.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Bad input: a case file, mesh file or argument. Carries file, line and field where known.
class InputError : public Error {
 public:
  /// \param message what was wrong and what was expected
  /// \param file    source file name ("" if not from a file)
  /// \param line    1-based line number (0 if unknown)
  /// \param field   dotted field path, e.g. "joints[3].axis" ("" if none)
  InputError(const std::string& message, std::string file = {}, int line = 0,
             std::string field = {})
      : Error(format(message, file, line, field)),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& m, const std::string& f, int l,
                            const std::string& fld) {
    std::ostringstream os;
    if (!f.empty()) {
      os << f;
      if (l > 0) os << ':' << l;
      os << ": ";
    }
    if (!fld.empty()) os << "field '" << fld << "': ";
    os << m;
    return os.str();
  }
  std::string file_;
  int line_;
  std::string field_;
};

/// A model with an unrestrained motion (a mechanism). The message names the joints and the
/// direction of the free motion.
class SingularStiffness : public Error {
 public:
  explicit SingularStiffness(const std::string& what) : Error(what) {}
};

/// A numerical failure of a solver (factorization, residual, loss of definiteness).
class SolverError : public Error {
 public:
  explicit SolverError(const std::string& what) : Error(what) {}
};

/// An element that is inverted or degenerate (det J <= 0).
class BadElement : public Error {
 public:
  explicit BadElement(const std::string& what) : Error(what) {}
};

}  // namespace stiffx

/// Always-on check: throws `ErrType` built from the streamed message when `cond` is false.
#define STIFFX_CHECK(cond, ErrType, msg)     \
  do {                                       \
    if (!(cond)) {                           \
      std::ostringstream stiffx_check_os_;   \
      stiffx_check_os_ << msg;               \
      throw ErrType(stiffx_check_os_.str()); \
    }                                        \
  } while (false)

/// Debug-only check of an internal invariant.
#define STIFFX_ASSERT(cond) assert(cond)
