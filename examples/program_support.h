#ifndef CDSP_EXAMPLES_PROGRAM_SUPPORT_H_
#define CDSP_EXAMPLES_PROGRAM_SUPPORT_H_

#include <functional>
#include <string>

#include "examples/symbol_probe.h"

namespace cdsp::program {

/// Exit codes shared by every cdsp program.
enum ExitCode {
  kExitOk = 0,
  kExitUsage = 1,  ///< bad command line (gflags' own code for it)
  kExitInvalidInput =
      2,  ///< input refused: unparsable or invalid mesh, bad option value
  kExitFileSystem = 3,  ///< a file could not be opened, read or written
  kExitInternal = 4,    ///< anything else: a bug, or out of memory
  kExitSolverFailed = 5,  ///< the reconstruction produced no usable shape
};

/// "VERSION\nBLAS (dgemm_): LIBRARY": what every program's --version prints
/// after its name, with the BLAS library CHOLMOD's dense kernels call.
std::string VersionText();

/// Makes sure OpenMP's idle threads sleep instead of spinning (CHOLMOD's
/// OpenMP threads otherwise compete with the solver's own on few cores).
/// The OpenMP runtime reads OMP_WAIT_POLICY once, when it is loaded, so
/// when the variable is unset this sets it and starts the program again
/// with the same arguments. Call first in main(); a user's own setting wins.
void UsePassiveOpenMpWaiting(char** argv);

/// Parses the command line with gflags (after setting usage and version
/// text) and refuses positional arguments. Returns on success; exits with
/// kExitUsage otherwise.
void ParseCommandLine(const std::string& usage, int* argc, char*** argv);

/// The file name of `path` without its folder and extension
/// ("out/bunny00.off" → "bunny00"), for naming derived outputs.
std::string FileStem(const std::string& path);

/// Runs `body`, turning every exception into one line on stderr,
/// "PROGRAM: error: MESSAGE", and the matching exit code.
int RunProgram(const char* program, const std::function<int()>& body);

}  // namespace cdsp::program

#endif  // CDSP_EXAMPLES_PROGRAM_SUPPORT_H_
