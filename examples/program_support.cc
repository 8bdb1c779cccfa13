#include "examples/program_support.h"

#include <gflags/gflags.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>

#include <unistd.h>

#include "curvature/errors.h"
#include "io/io_errors.h"

namespace cdsp::program {

std::string VersionText() {
  const std::string blas = LibraryServingSymbol("dgemm_");
  return std::string(CDSP_VERSION) +
         "\nBLAS (dgemm_): " + (blas.empty() ? "none loaded" : blas);
}

void UsePassiveOpenMpWaiting(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  ::execv("/proc/self/exe", argv);
  // Could not start again (no /proc): run on with the runtime's default.
}

void ParseCommandLine(const std::string& usage, int* argc, char*** argv) {
  gflags::SetUsageMessage(usage + "\n(--helpshort lists this program's own flags; --helpmatch=solver_flags the "
                                  "solver's, for the programs that solve)");
  gflags::SetVersionString(VersionText());
  gflags::ParseCommandLineFlags(argc, argv, /*remove_flags=*/true);
  if (*argc > 1) {
    std::fprintf(stderr, "%s: error: unexpected argument '%s' (see --help)\n",
                 gflags::ProgramInvocationShortName(), (*argv)[1]);
    std::exit(kExitUsage);
  }
}

std::string FileStem(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

int RunProgram(const char* program, const std::function<int()>& body) {
  auto fail = [&](ExitCode code, const char* message) {
    std::fprintf(stderr, "%s: error: %s\n", program, message);
    return code;
  };
  try {
    return body();
  } catch (const MeshParseError& e) {
    return fail(kExitInvalidInput, e.what());
  } catch (const IoError& e) {
    return fail(kExitFileSystem, e.what());
  } catch (const InvalidInputError& e) {
    return fail(kExitInvalidInput, e.what());
  } catch (const Error& e) {  // a failed solve
    return fail(kExitSolverFailed, e.what());
  } catch (const std::bad_alloc&) {
    return fail(kExitInternal, "out of memory");
  } catch (const std::exception& e) {
    return fail(kExitInternal, e.what());
  }
}

}  // namespace cdsp::program
