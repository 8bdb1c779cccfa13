// docs/robustness.md, run: every row of its catalogue is a command that must
// fail with exactly its exit code and message, leave every input as it was
// (checksums) and write nothing. Signals and the saved iterate have tests of
// their own below.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cdsp/io/mesh_io.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

using testing::FileBytes;
using testing::ScratchFolder;

struct CatalogueRow {
  int line = 0;
  std::string command;  // starts with the program's name
  int exit_code = 0;
  std::string message;  // "…" matches any text
};

// The cell's text between its first pair of backticks.
std::string InBackticks(const std::string& cell) {
  const std::size_t open = cell.find('`');
  const std::size_t close = cell.find('`', open + 1);
  return open == std::string::npos || close == std::string::npos
             ? ""
             : cell.substr(open + 1, close - open - 1);
}

// Rows "| problem | `command` | exit | `message` |" of the catalogue.
std::vector<CatalogueRow> ReadCatalogue() {
  std::ifstream doc(CDSP_ROBUSTNESS_DOC);
  std::vector<CatalogueRow> rows;
  std::string line;
  for (int number = 1; std::getline(doc, line); ++number) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line.substr(1));
    for (std::string cell; std::getline(cells_in, cell, '|');)
      cells.push_back(cell);
    if (cells.size() < 4) continue;
    CatalogueRow row;
    row.line = number;
    row.command = InBackticks(cells[1]);
    if (row.command.rfind("cdsp_", 0) != 0)
      continue;  // a header or a row of another table
    row.exit_code = std::stoi(cells[2]);
    row.message = InBackticks(cells[3]);
    rows.push_back(row);
  }
  return rows;
}

// `text` against `pattern`, where "…" matches any run of characters.
bool Matches(const std::string& text, const std::string& pattern) {
  const std::string any = "…";
  std::size_t at = 0, from = 0;
  bool first = true;
  for (;;) {
    const std::size_t wildcard = pattern.find(any, from);
    const std::string piece =
        pattern.substr(from, wildcard == std::string::npos ? std::string::npos
                                                           : wildcard - from);
    if (wildcard == std::string::npos) {
      // The last piece ends the text.
      return text.size() >= at + piece.size() &&
             text.compare(text.size() - piece.size(), piece.size(), piece) ==
                 0 &&
             (!first || text.size() == piece.size());
    }
    const std::size_t found =
        first ? (text.compare(0, piece.size(), piece) == 0 ? 0
                                                           : std::string::npos)
              : text.find(piece, at);
    if (found == std::string::npos) return false;
    at = found + piece.size();
    from = wildcard + any.size();
    first = false;
  }
}

std::uint64_t Checksum(const std::string& bytes) {  // FNV-1a
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : bytes) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

const std::map<std::string, std::string>& Programs() {
  static const std::map<std::string, std::string> programs = {
      {"cdsp_check", CDSP_CHECK},
      {"cdsp_curvature", CDSP_CURVATURE},
      {"cdsp_edit", CDSP_EDIT},
      {"cdsp_reproduce", CDSP_REPRODUCE},
      {"cdsp_studio", CDSP_STUDIO}};
  return programs;
}

// A folder holding the catalogue's inputs: tests/robustness/, elephant.off
// (libcgal-demo), a folder named folder.off, and an empty out/ for outputs.
class CatalogueFolder {
 public:
  CatalogueFolder() {
    for (const std::string& name :
         testing::ScratchFolder::EntriesOf(CDSP_ROBUSTNESS_INPUTS))
      inputs_[name] = folder_.Write(
          name, FileBytes(std::string(CDSP_ROBUSTNESS_INPUTS) + "/" + name));
    inputs_["elephant.off"] = folder_.Write(
        "elephant.off", FileBytes(testing::CgalMesh("elephant.off")));
    ::mkdir(folder_.File("folder.off").c_str(), 0755);
    ::mkdir(folder_.File("out").c_str(), 0755);
    for (const auto& [name, path] : inputs_)
      checksums_[name] = Checksum(FileBytes(path));
    entries_ = folder_.Entries();
  }
  const std::string& path() const { return folder_.path(); }

  // Everything as it was: the same entries, the same bytes, out/ empty.
  void ExpectUntouched() const {
    EXPECT_EQ(folder_.Entries(), entries_);
    EXPECT_EQ(testing::ScratchFolder::EntriesOf(folder_.File("out")),
              std::vector<std::string>{});
    EXPECT_EQ(testing::ScratchFolder::EntriesOf(folder_.File("folder.off")),
              std::vector<std::string>{});
    for (const auto& [name, path] : inputs_)
      EXPECT_EQ(Checksum(FileBytes(path)), checksums_.at(name)) << name;
  }

 private:
  ScratchFolder folder_;
  std::map<std::string, std::string> inputs_;
  std::map<std::string, std::uint64_t> checksums_;
  std::vector<std::string> entries_;
};

TEST(Robustness, EveryCatalogueRowFailsAsDocumentedAndLosesNothing) {
  const std::vector<CatalogueRow> rows = ReadCatalogue();
  ASSERT_GE(rows.size(), 40u)
      << "the catalogue in " << CDSP_ROBUSTNESS_DOC << " was not read";
  const CatalogueFolder folder;
  for (const CatalogueRow& row : rows) {
    SCOPED_TRACE("docs/robustness.md:" + std::to_string(row.line) + ": " +
                 row.command);
    const std::size_t space = row.command.find(' ');
    const std::string name = row.command.substr(0, space);
    ASSERT_EQ(Programs().count(name), 1u) << name;
    const testing::ProgramRun run = testing::RunProgram(
        Programs().at(name),
        space == std::string::npos ? "" : row.command.substr(space + 1),
        folder.path());
    EXPECT_EQ(run.exit_code, row.exit_code) << run.err;
    EXPECT_TRUE(Matches(run.err, row.message + "\n")) << "stderr: " << run.err;
    folder.ExpectUntouched();
  }
}

TEST(Robustness, WildcardsMatchAnyTextAndNothingElse) {
  EXPECT_TRUE(Matches("abc\n", "abc\n"));
  EXPECT_FALSE(Matches("abcd\n", "abc\n"));
  EXPECT_FALSE(Matches("xabc\n", "abc\n"));
  EXPECT_TRUE(Matches("a 70 MB b\n", "a … b\n"));
  EXPECT_TRUE(Matches("a  b\n", "a … b\n"));  // "…" may match nothing
  EXPECT_FALSE(
      Matches("a b\n", "a … b\n"));  // but the spaces around it are text
  EXPECT_FALSE(Matches("a 70 MB c\n", "a … b\n"));
  EXPECT_TRUE(Matches("x: 1 and 2\n", "x: … and …\n"));
}

// A program started in the background, its output captured to files.
class RunningProgram {
 public:
  RunningProgram(const std::string& program,
                 const std::vector<std::string>& arguments,
                 const std::string& folder)
      : out_(capture_.File("out")), err_(capture_.File("err")) {
    pid_ = ::fork();
    if (pid_ == 0) {
      if (::chdir(folder.c_str()) != 0) ::_exit(126);
      if (!std::freopen(out_.c_str(), "w", stdout) ||
          !std::freopen(err_.c_str(), "w", stderr))
        ::_exit(126);
      std::vector<char*> argv;
      std::string name = program;
      argv.push_back(name.data());
      std::vector<std::string> copies = arguments;
      for (std::string& a : copies) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
  }
  ~RunningProgram() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  // Waits until stdout contains `text` (false after `seconds`, or if the
  // program ended first).
  bool WaitForOutput(const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (FileBytes(out_).find(text) != std::string::npos) return true;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        status_ = status;
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  void Signal(int signal) { ::kill(pid_, signal); }
  // The exit code once it ends (-1: killed by a signal).
  int Wait() {
    if (!exited_) {
      ::waitpid(pid_, &status_, 0);
      exited_ = true;
    }
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  std::string err() const { return FileBytes(err_); }

 private:
  ScratchFolder capture_;
  std::string out_, err_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

// A solve of the elephant long enough to be interrupted in the middle: every
// iteration printed, one thread.
std::vector<std::string> LongSolve(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"--input=elephant.off",
                                        "--output=out/r.off",
                                        "--report=out/r.json",
                                        "--op=clamp",
                                        "--min=-5",
                                        "--max=5",
                                        "--verbose",
                                        "--threads=1",
                                        "--max_outer_iterations=20",
                                        "--min_sigma_gain=0"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

TEST(Robustness, SigintStopsTheSolveAndWritesNothing) {
  const CatalogueFolder folder;
  RunningProgram edit(CDSP_EDIT, LongSolve({}), folder.path());
  ASSERT_TRUE(edit.WaitForOutput("  lm 2:", 120)) << edit.err();
  edit.Signal(SIGINT);
  EXPECT_EQ(edit.Wait(), 128 + SIGINT) << edit.err();
  EXPECT_TRUE(Matches(edit.err(),
                      "cdsp_edit: interrupted (SIGINT): stopping\ncdsp_edit: "
                      "stopped after … LM iterations; "
                      "nothing written\n"))
      << edit.err();
  folder.ExpectUntouched();
}

TEST(Robustness, SigtermWithSaveInterruptedKeepsTheBestShapeApart) {
  const CatalogueFolder folder;
  RunningProgram edit(CDSP_EDIT, LongSolve({"--save_interrupted=out/best.ply"}),
                      folder.path());
  ASSERT_TRUE(edit.WaitForOutput("outer 1:", 300)) << edit.err();
  edit.Signal(SIGTERM);
  EXPECT_EQ(edit.Wait(), 128 + SIGTERM) << edit.err();
  EXPECT_TRUE(Matches(edit.err(),
                      "cdsp_edit: interrupted (SIGTERM): stopping after the "
                      "current iteration to save the best shape "
                      "so far (again to quit at once)\ncdsp_edit: stopped "
                      "after … LM iterations (sigma 0.…); wrote "
                      "the best shape so far to out/best.ply, nothing else\n"))
      << edit.err();
  EXPECT_EQ(testing::ScratchFolder::EntriesOf(folder.path() + "/out"),
            std::vector<std::string>{"best.ply"});
  const Mesh best = ReadMesh(folder.path() + "/out/best.ply");
  const Mesh input = ReadMesh(folder.path() + "/elephant.off");
  EXPECT_EQ(best.faces, input.faces);
  EXPECT_NE(best.positions, input.positions);  // one outer iteration's work
}

TEST(Robustness, ASecondSignalQuitsAtOnce) {
  // With --save_interrupted the first signal waits for the iteration; the
  // second ends the program without saving.
  const CatalogueFolder folder;
  RunningProgram edit(CDSP_EDIT, LongSolve({"--save_interrupted=out/best.ply"}),
                      folder.path());
  ASSERT_TRUE(edit.WaitForOutput("  lm 1:", 120)) << edit.err();
  edit.Signal(SIGINT);
  edit.Signal(SIGINT);
  const int exit_code = edit.Wait();
  EXPECT_EQ(exit_code, 128 + SIGINT) << edit.err();
  // Either the second signal came first (nothing saved), or the iteration
  // ended between the two and the save had begun (it then completes).
  if (testing::ScratchFolder::EntriesOf(folder.path() + "/out").empty()) {
    EXPECT_TRUE(Matches(edit.err(),
                        "…\ncdsp_edit: stopped (SIGINT); nothing written\n"))
        << edit.err();
  } else {
    EXPECT_EQ(testing::ScratchFolder::EntriesOf(folder.path() + "/out"),
              std::vector<std::string>{"best.ply"});
  }
}

}  // namespace
}  // namespace cdsp
