#ifndef CDSP_TESTS_TEST_SUPPORT_H_
#define CDSP_TESTS_TEST_SUPPORT_H_

// Shared by the test suites: where the real meshes are, scratch folders,
// and small file helpers.

#include <gtest/gtest.h>

#include <string>

namespace cdsp::testing {

/// A mesh of ../shared/data/meshes (see its README).
std::string SharedMesh(const std::string& name);
/// A mesh of Debian's libcgal-demo, unpacked into the build tree.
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

 private:
  std::string path_;
};

/// The bytes of a file ("" when it cannot be read).
std::string FileBytes(const std::string& path);
bool FileExists(const std::string& path);

}  // namespace cdsp::testing

#endif  // CDSP_TESTS_TEST_SUPPORT_H_
