#include "tests/test_support.h"

#include <ceres/gradient_checker.h>
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace cdsp::testing {
namespace {

// The path, after a test failure that says where the file comes from when
// it is missing.
std::string RequireFile(const std::string& path, const std::string& source) {
  if (!FileExists(path))
    ADD_FAILURE() << "test mesh " << path << " is missing: " << source;
  return path;
}

void RemoveTree(const std::string& path) {
  if (DIR* dir = ::opendir(path.c_str())) {
    while (const dirent* entry = ::readdir(dir)) {
      const std::string name = entry->d_name;
      if (name == "." || name == "..") continue;
      const std::string child = path + "/" + name;
      struct stat info;
      if (::lstat(child.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
        ::chmod(child.c_str(), 0700);
        RemoveTree(child);
      } else {
        ::unlink(child.c_str());
      }
    }
    ::closedir(dir);
  }
  ::rmdir(path.c_str());
}

}  // namespace

std::string FixtureMesh(const std::string& name) {
  return RequireFile(std::string(CDSP_FIXTURE_MESH_DIR) + "/" + name,
                     "it belongs to the source tree (tests/meshes/); restore "
                     "it from the repository");
}

std::string CgalMesh(const std::string& name) {
  return RequireFile(std::string(CDSP_CGAL_MESH_DIR) + "/" + name,
                     "it comes from Debian's libcgal-demo, unpacked when cdsp "
                     "is configured; scripts/setup.sh "
                     "installs the package and configures again");
}

ScratchFolder::ScratchFolder() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern =
      std::string(base != nullptr ? base : "/tmp") + "/cdsp-test-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) {
    ADD_FAILURE() << "cannot create a scratch folder";
  }
  path_ = pattern;
}

ScratchFolder::~ScratchFolder() {
  ::chmod(path_.c_str(), 0700);
  RemoveTree(path_);
}

std::string ScratchFolder::File(const std::string& name) const {
  return path_ + "/" + name;
}

std::string ScratchFolder::Write(const std::string& name,
                                 const std::string& content) const {
  const std::string path = File(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::vector<std::string> ScratchFolder::Entries() const {
  return EntriesOf(path_);
}

std::vector<std::string> ScratchFolder::EntriesOf(const std::string& folder) {
  std::vector<std::string> names;
  if (DIR* dir = ::opendir(folder.c_str())) {
    while (const dirent* entry = ::readdir(dir)) {
      const std::string name = entry->d_name;
      if (name != "." && name != "..") names.push_back(name);
    }
    ::closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string MarkedSection(const std::string& path, const std::string& name) {
  const std::string doc = FileBytes(path);
  const std::string begin = "<!-- " + name + " -->\n",
                    end = "<!-- end of " + name + " -->";
  const std::size_t from = doc.find(begin), to = doc.find(end);
  if (doc.empty() || from == std::string::npos || to == std::string::npos ||
      to < from) {
    ADD_FAILURE() << path << " holds no section '" << name << "'";
    return "";
  }
  return doc.substr(from + begin.size(), to - from - begin.size());
}

std::string FileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

bool FileExists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

ProgramRun RunProgram(const std::string& program, const std::string& arguments,
                      const std::string& folder) {
  ScratchFolder capture;
  const std::string command =
      (folder.empty() ? "" : "cd " + Quote(folder) + " && ") + Quote(program) +
      " " + arguments + " >" + Quote(capture.File("out")) + " 2>" +
      Quote(capture.File("err"));
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          FileBytes(capture.File("out")), FileBytes(capture.File("err"))};
}

// Compared entry by entry relative to the largest entry: Ceres' own per-entry
// relative error is meaningless for entries that are zero up to rounding (1e-12
// against −1e-12 counts as 2).
double JacobianError(const ceres::CostFunction& cost,
                     const std::vector<double*>& parameters) {
  ceres::NumericDiffOptions options;
  // Ridders starts from 1% of a coordinate's value by default. On a mesh
  // whose edges are a few percent of its coordinates and whose curvature
  // derivatives reach 1e4 (a 3.5k-vertex scanned bunny), steps that large, and
  // even 1e-4, give extrapolations off by up to 10% here, while plain central
  // differences at 1e-5 to 1e-9 agree with each other and with the
  // Jacobian to 1e-8. From 1e-6 Ridders converges.
  options.ridders_relative_initial_step_size = 1e-6;
  const ceres::GradientChecker checker(
      &cost, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr),
      options);
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(parameters.data(), 1e-6, &results);
  EXPECT_TRUE(results.return_value) << results.error_log;
  double largest = 0, error = 0;
  for (std::size_t k = 0; k < results.jacobians.size(); ++k) {
    largest =
        std::max(largest, results.numeric_jacobians[k].cwiseAbs().maxCoeff());
    error =
        std::max(error, (results.jacobians[k] - results.numeric_jacobians[k])
                            .cwiseAbs()
                            .maxCoeff());
  }
  return largest > 0 ? error / largest : error;
}

}  // namespace cdsp::testing
