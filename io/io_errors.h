#ifndef CDSP_IO_IO_ERRORS_H_
#define CDSP_IO_IO_ERRORS_H_

#include <string>
#include <vector>

#include "cdsp/core/errors.h"
#include "cdsp/io/mesh_validation.h"

namespace cdsp {

/// A file that cannot be opened, read or written, or whose extension names
/// no supported format. `what()` starts with the path.
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& message)
      : Error(path + ": " + message), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// A mesh file whose content does not follow its format. `what()` reads
/// "PATH:LINE: message" for text formats and "PATH: message" for binary ones
/// (line() is then 0).
class MeshParseError : public IoError {
 public:
  MeshParseError(const std::string& path, int line, const std::string& message)
      : IoError(line > 0 ? path + ":" + std::to_string(line) : path, message),
        line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

/// A mesh that parsed but that cdsp cannot process: see MeshProblemKind.
/// `what()` names the file and every problem on one line.
class InvalidMeshError : public InvalidInputError {
 public:
  InvalidMeshError(const std::string& path, std::vector<MeshProblem> problems);
  const std::string& path() const { return path_; }
  const std::vector<MeshProblem>& problems() const { return problems_; }

 private:
  std::string path_;
  std::vector<MeshProblem> problems_;
};

}  // namespace cdsp

#endif  // CDSP_IO_IO_ERRORS_H_
