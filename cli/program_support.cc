#include "cli/program_support.h"

#include <gflags/gflags.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <new>
#include <thread>

#include "cdsp/core/errors.h"
#include "cdsp/io/io_errors.h"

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
  gflags::SetUsageMessage(usage +
                          "\n(--helpshort lists this program's own flags; "
                          "--helpmatch=solver_flags the "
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

namespace interrupts {
namespace {

std::atomic<int> received{0};
std::atomic<bool> wait_for_program{false};
std::mutex mutex;
std::condition_variable writers_done;
int writers = 0;
bool committed = false;  // outputs are (being) written: never end by force
const char* program_name = "";

// Ends the program now unless it is writing or has written its outputs.
void ForceEnd(int signal) {
  std::unique_lock<std::mutex> lock(mutex);
  writers_done.wait(lock, [] { return writers == 0; });
  if (committed) return;
  std::fprintf(stderr, "%s: stopped (%s); nothing written\n", program_name,
               SignalName());
  std::fflush(stderr);
  std::_Exit(128 + signal);
}

int signal_pipe[2] = {-1, -1};

// The handler only passes the signal on: Watch does the rest.
void OnSignal(int signal) {
  const unsigned char byte = static_cast<unsigned char>(signal);
  [[maybe_unused]] const ssize_t written = ::write(signal_pipe[1], &byte, 1);
}

void Watch(double grace_seconds) {
  for (;;) {
    unsigned char byte = 0;
    const ssize_t got = ::read(signal_pipe[0], &byte, 1);
    if (got != 1) continue;
    const int signal = byte;
    if (received.exchange(signal) != 0) {
      ForceEnd(signal);  // a second signal
      continue;
    }
    if (wait_for_program) {
      std::fprintf(stderr,
                   "%s: interrupted (%s): stopping after the current iteration "
                   "to save the best shape "
                   "so far (again to quit at once)\n",
                   program_name, SignalName());
      continue;
    }
    std::fprintf(stderr, "%s: interrupted (%s): stopping\n", program_name,
                 SignalName());
    std::thread([signal, grace_seconds] {
      std::this_thread::sleep_for(std::chrono::duration<double>(grace_seconds));
      ForceEnd(signal);
    }).detach();
  }
}

}  // namespace

void Install(const char* program, double grace_seconds) {
  program_name = program;
  if (::pipe(signal_pipe) != 0) return;  // no pipe: the default handling stays
  struct sigaction action = {};
  action.sa_handler = OnSignal;
  action.sa_flags = SA_RESTART;  // the program's own reads and writes carry on
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction previous = {};
    ::sigaction(signal, nullptr, &previous);
    // A signal the caller ignores (a background job's SIGINT) stays ignored.
    if (previous.sa_handler != SIG_IGN) ::sigaction(signal, &action, nullptr);
  }
  std::thread(Watch, grace_seconds).detach();
}

bool Interrupted() { return received.load() != 0; }
int Signal() { return received.load(); }
const char* SignalName() {
  return received.load() == SIGTERM ? "SIGTERM" : "SIGINT";
}
int ExitCode() { return 128 + received.load(); }
void SetWaitForProgram(bool wait) { wait_for_program = wait; }

WritingOutputs::WritingOutputs() {
  std::lock_guard<std::mutex> lock(mutex);
  ++writers;
  committed = true;
}

WritingOutputs::~WritingOutputs() {
  std::lock_guard<std::mutex> lock(mutex);
  if (--writers == 0) writers_done.notify_all();
}

}  // namespace interrupts

void WriteOutputs(const std::vector<FileContent>& files) {
  const interrupts::WritingOutputs writing;
  WriteFilesAtomically(files);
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
  } catch (const InsufficientMemoryError& e) {
    return fail(kExitInternal, e.what());
  } catch (const SolverError& e) {
    return fail(kExitSolverFailed, e.what());
  } catch (const Error&
               e) {  // rendering, PNG encoding, ordering: not the solve's fault
    return fail(kExitInternal, e.what());
  } catch (const std::bad_alloc&) {
    return fail(kExitInternal, "out of memory");
  } catch (const std::exception& e) {
    return fail(kExitInternal, e.what());
  }
}

}  // namespace cdsp::program
