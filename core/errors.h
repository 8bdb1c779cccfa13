#ifndef CDSP_CORE_ERRORS_H_
#define CDSP_CORE_ERRORS_H_

#include <stdexcept>
#include <string>

namespace cdsp {

/// Base class of every exception cdsp throws. Programs catch it, print
/// `what()` on one line and exit with a non-zero code.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Input that cdsp cannot work with: a malformed mesh, an option out of its
/// range, a vertex id that does not exist.
class InvalidInputError : public Error {
 public:
  explicit InvalidInputError(const std::string& message) : Error(message) {}
};

/// Geometry on which a quantity is undefined: a region of zero area, a face
/// of zero area, an edge of zero length. `vertex()` is where it was met.
class DegenerateGeometryError : public InvalidInputError {
 public:
  DegenerateGeometryError(int vertex, const std::string& message)
      : InvalidInputError(message), vertex_(vertex) {}
  int vertex() const { return vertex_; }

 private:
  int vertex_;
};

/// Work that would not fit in memory, refused before it starts (the
/// reconstruction's memory estimate, ReconstructionOptions::memory_limit_mb).
class InsufficientMemoryError : public Error {
 public:
  explicit InsufficientMemoryError(const std::string& message)
      : Error(message) {}
};

/// A reconstruction that did not produce a usable shape: Ceres failed, the
/// positions became NaN, or faces collapsed or flipped. Never returned as a
/// result.
class SolverError : public Error {
 public:
  explicit SolverError(const std::string& message) : Error(message) {}
};

}  // namespace cdsp

#endif  // CDSP_CORE_ERRORS_H_
