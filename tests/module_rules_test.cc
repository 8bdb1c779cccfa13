// The module rules of docs/architecture.md, read from the source tree: a
// module's internal headers (its CMakeLists.txt's INTERNAL_HEADERS) are
// included by its own sources and the tests only, never by another module,
// a program or one of its own public headers; and a module includes only
// the modules it depends on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace cdsp {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = CDSP_SOURCE_DIR;

// The library's modules, in the order of docs/architecture.md's picture.
const std::vector<std::string> kModules = {
    "core", "curvature", "io",     "render", "openmesh",
    "cgal", "residuals", "solver", "web"};

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The words after `key` in a cdsp_add_module(...) call, up to the next key.
std::set<std::string> ModuleList(const std::string& module,
                                 const std::string& key) {
  const std::string cmake = ReadText(kRoot / module / "CMakeLists.txt");
  const std::size_t call = cmake.find("cdsp_add_module(");
  const std::string args =
      cmake.substr(call, cmake.find(')', call) - call);
  std::set<std::string> words;
  std::istringstream in(args);
  std::string word;
  bool inside = false;
  while (in >> word) {
    if (word == "INTERNAL_HEADERS" || word == "DEPENDS" || word == "PRIVATE") {
      inside = word == key || (inside && word == "PRIVATE");
      continue;
    }
    if (inside) words.insert(word);
  }
  return words;
}

// Every "cdsp/MODULE/header.h" a file includes, as (module, header).
std::vector<std::pair<std::string, std::string>> Includes(
    const fs::path& path) {
  static const std::regex include(R"re(#include "cdsp/(\w+)/(\w+\.h)")re");
  const std::string text = ReadText(path);
  std::vector<std::pair<std::string, std::string>> found;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), include);
       it != std::sregex_iterator(); ++it)
    found.emplace_back((*it)[1], (*it)[2]);
  return found;
}

// The source files of the tree outside tests/ and the build folders, with
// the folder they are in.
std::vector<std::pair<std::string, fs::path>> SourceFiles() {
  std::vector<std::pair<std::string, fs::path>> files;
  for (const fs::directory_entry& folder : fs::directory_iterator(kRoot)) {
    const std::string name = folder.path().filename().string();
    if (!folder.is_directory() || name == "tests" || name[0] == '.' ||
        name.rfind("build", 0) == 0)
      continue;
    for (const fs::directory_entry& file :
         fs::recursive_directory_iterator(folder.path())) {
      const std::string ext = file.path().extension().string();
      if (file.is_regular_file() && (ext == ".cc" || ext == ".h"))
        files.emplace_back(name, file.path());
    }
  }
  return files;
}

TEST(ModuleRules, InternalHeadersStayInTheirModule) {
  std::map<std::string, std::set<std::string>> internal;
  int internal_headers = 0;
  for (const std::string& module : kModules) {
    internal[module] = ModuleList(module, "INTERNAL_HEADERS");
    internal_headers += static_cast<int>(internal[module].size());
  }
  EXPECT_GT(internal_headers, 5);  // the lists were read
  int files = 0;
  for (const auto& [folder, path] : SourceFiles()) {
    ++files;
    const bool public_header =
        path.extension() == ".h" && internal.count(folder) > 0 &&
        internal[folder].count(path.filename().string()) == 0;
    for (const auto& [module, header] : Includes(path)) {
      if (internal[module].count(header) == 0) continue;
      EXPECT_TRUE(module == folder && !public_header)
          << path.lexically_relative(kRoot) << " includes the internal header "
          << module << "/" << header;
    }
  }
  EXPECT_GT(files, 100);
}

TEST(ModuleRules, AModuleIncludesOnlyTheModulesItDependsOn) {
  // What each module may include: its DEPENDS and, through them, theirs.
  std::map<std::string, std::set<std::string>> reach;
  for (const std::string& module : kModules) {  // lower modules come first
    std::set<std::string>& mine = reach[module];
    mine.insert(module);
    for (const std::string& dependency : ModuleList(module, "DEPENDS")) {
      if (dependency.rfind("cdsp::", 0) != 0) continue;
      const std::string name = dependency.substr(6);
      if (std::find(kModules.begin(), kModules.end(), name) == kModules.end())
        continue;  // cdsp::blas: the BLAS choice, no headers
      ASSERT_TRUE(reach.count(name) > 0)
          << module << " depends on " << name << ", which comes later";
      mine.insert(reach[name].begin(), reach[name].end());
    }
  }
  EXPECT_EQ(reach["core"].size(), 1u);
  EXPECT_GT(reach["web"].size(), 5u);
  for (const auto& [folder, path] : SourceFiles()) {
    if (reach.count(folder) == 0) continue;  // programs, python, benchmarks
    for (const auto& [module, header] : Includes(path))
      EXPECT_TRUE(reach[folder].count(module) > 0)
          << path.lexically_relative(kRoot) << " includes " << module << "/"
          << header << " but " << folder << " does not depend on " << module;
  }
}

}  // namespace
}  // namespace cdsp
