#ifndef CDSP_TESTS_TEST_SUPPORT_H_
#define CDSP_TESTS_TEST_SUPPORT_H_

// Shared by the test suites: where the real meshes are, scratch folders,
// small file helpers, and running the programs.

#include <ceres/cost_function.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace cdsp::testing {

/// A small mesh the project ships under tests/meshes/ (see its README).
std::string FixtureMesh(const std::string& name);
/// A mesh of Debian's libcgal-demo, unpacked into the build tree when cdsp
/// is configured.
std::string CgalMesh(const std::string& name);

/// A fresh folder, removed with everything in it when the object dies.
class ScratchFolder {
 public:
  ScratchFolder();
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const std::string& path() const { return path_; }
  /// path() + "/" + name
  std::string File(const std::string& name) const;
  /// Writes `content` to File(name) and returns that path.
  std::string Write(const std::string& name, const std::string& content) const;
  /// Names of the entries in the folder, sorted.
  std::vector<std::string> Entries() const;
  /// Names of the entries in any folder, sorted (none when it cannot be read).
  static std::vector<std::string> EntriesOf(const std::string& folder);

 private:
  std::string path_;
};

/// True in a build with AddressSanitizer, where every sample of a sampled
/// check costs about ten times as much. The release build runs every check
/// in full; the sanitizer build needs each code path, not each sample.
constexpr bool kUnderSanitizer =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

/// `full` samples in a release build, a fifth of them (at least three, so
/// that a rotation over three cases still sees each) under AddressSanitizer.
inline int SampleBudget(int full) {
  return kUnderSanitizer ? std::min(full, std::max(3, full / 5)) : full;
}

/// The largest difference between `cost`'s Jacobian and Ceres' numeric
/// one (GradientChecker, Ridders' extrapolation) at `parameters`, relative
/// to the numeric Jacobian's largest entry; records a failure when the cost
/// cannot be evaluated there.
double JacobianError(const ceres::CostFunction& cost,
                     const std::vector<double*>& parameters);

/// The text of `path` between the lines "<!-- NAME -->" and
/// "<!-- end of NAME -->" (a generated table the docs hold); records a
/// failure and returns "" when the file or a marker is missing.
std::string MarkedSection(const std::string& path, const std::string& name);

/// The bytes of a file ("" when it cannot be read).
std::string FileBytes(const std::string& path);
bool FileExists(const std::string& path);

/// `text` in single quotes for the shell.
std::string Quote(const std::string& text);

/// What a program printed and returned.
struct ProgramRun {
  int exit_code;  ///< -1 when it did not exit normally
  std::string out, err;
};

/// Runs `program` with shell-quoted `arguments`, in `folder` when given.
ProgramRun RunProgram(const std::string& program, const std::string& arguments,
                      const std::string& folder = "");

}  // namespace cdsp::testing

#endif  // CDSP_TESTS_TEST_SUPPORT_H_
