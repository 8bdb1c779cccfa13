#ifndef CDSP_CLI_PROGRAM_SUPPORT_H_
#define CDSP_CLI_PROGRAM_SUPPORT_H_

#include <functional>
#include <string>
#include <vector>

#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/io/file_access.h"
#include "cli/symbol_probe.h"

namespace cdsp::program {

/// Exit codes shared by every cdsp program.
enum ExitCode {
  kExitOk = 0,
  kExitUsage = 1,  ///< bad command line (gflags' own code for it)
  kExitInvalidInput =
      2,  ///< input refused: unparsable or invalid mesh, bad option value
  kExitFileSystem = 3,  ///< a file could not be opened, read or written
  kExitInternal = 4,    ///< out of memory (or refused as too large), a library
                        ///< failure outside the solve, or a bug
  kExitSolverFailed = 5,  ///< the reconstruction produced no usable shape
  /// --strict: the result was written, but fell far short of its targets
  /// (ReconstructionReport::shortfall)
  kExitShortfall = 6,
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

/// Ctrl-C (SIGINT) and SIGTERM for programs that run long. Install() in
/// main() catches both (a signal the caller ignores stays ignored) and
/// hands them to a watcher thread, so no work is cut off mid-write.
///
/// On the first signal, Interrupted() turns true (the reconstruction polls
/// it through ReconstructionOptions::interrupted and returns its best shape
/// so far), a note goes to stderr, and the program gets `grace_seconds` to
/// stop by itself; after that it ends with exit code 128 + the signal and
/// "nothing written". With SetWaitForProgram(true) (the program saves the
/// best shape so far) there is no time limit, and a second signal ends the
/// program at once. A forced end never happens inside a WritingOutputs
/// scope: once writing began, the program finishes.
namespace interrupts {
void Install(const char* program, double grace_seconds);
bool Interrupted();
/// The signal received (SIGINT or SIGTERM), 0 before any.
int Signal();
/// "SIGINT" or "SIGTERM".
const char* SignalName();
/// What a program that stopped on a signal returns: 128 + the signal.
int ExitCode();
void SetWaitForProgram(bool wait);

/// While one exists, a forced end waits; from its creation on, the
/// program is committed to finishing (its outputs are being written).
class WritingOutputs {
 public:
  WritingOutputs();
  ~WritingOutputs();
  WritingOutputs(const WritingOutputs&) = delete;
  WritingOutputs& operator=(const WritingOutputs&) = delete;
};
}  // namespace interrupts

/// Writes a run's outputs together (WriteFilesAtomically) inside a
/// WritingOutputs scope, so that no interrupt cuts the writing short.
void WriteOutputs(const std::vector<FileContent>& files);

/// Runs `body`, turning every exception into one line on stderr,
/// "PROGRAM: error: MESSAGE", and the matching exit code.
int RunProgram(const char* program, const std::function<int()>& body);

}  // namespace cdsp::program

#endif  // CDSP_CLI_PROGRAM_SUPPORT_H_
