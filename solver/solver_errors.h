#ifndef CDSP_SOLVER_SOLVER_ERRORS_H_
#define CDSP_SOLVER_SOLVER_ERRORS_H_

#include <string>

#include "cdsp/core/errors.h"

namespace cdsp {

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

#endif  // CDSP_SOLVER_SOLVER_ERRORS_H_
