// The programs, run as a user runs them: output, exit codes, and files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/test_support.h"

namespace cdsp {
namespace {

using testing::FileBytes;
using testing::ScratchFolder;

struct ProgramRun {
  int exit_code;
  std::string out, err;
};

std::string Quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

ProgramRun RunProgram(const std::string& program,
                      const std::string& arguments) {
  ScratchFolder folder;
  const std::string command = Quote(program) + " " + arguments + " >" +
                              Quote(folder.File("out")) + " 2>" +
                              Quote(folder.File("err"));
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          FileBytes(folder.File("out")), FileBytes(folder.File("err"))};
}

bool Contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

TEST(CdspCheck, VersionNamesOpenBlas) {
  const ProgramRun run = RunProgram(CDSP_CHECK, "--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("cdsp_check version " CDSP_VERSION "\n", 0), 0u) << run.out;
  EXPECT_TRUE(Contains(run.out, "BLAS (dgemm_): ")) << run.out;
  EXPECT_TRUE(Contains(run.out, "openblas")) << run.out;
}

TEST(CdspCheck, ValidMeshWithHolesAndIsolatedVertices) {
  const std::string path = testing::SharedMesh("bun_zipper.ply");
  const std::string before = FileBytes(path);
  const ProgramRun run = RunProgram(CDSP_CHECK, "--input=" + Quote(path));
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "vertices        35947 (1113 unreferenced)"))
      << run.out;
  EXPECT_TRUE(Contains(run.out, "boundary        223 edges in 5 loops"))
      << run.out;
  EXPECT_TRUE(Contains(run.out, "genus           0")) << run.out;
  EXPECT_TRUE(Contains(run.out, "note: 1113 unreferenced vertices")) << run.out;
  EXPECT_TRUE(Contains(run.out, "\nvalid\n")) << run.out;
  EXPECT_EQ(FileBytes(path), before);
}

TEST(CdspCheck, NonManifoldMeshFails) {
  const ProgramRun run = RunProgram(
      CDSP_CHECK,
      "--input=" + Quote(testing::SharedMesh("bun_zipper_res2.ply")));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(
      Contains(run.out, "error: 150 non-manifold edges (first: edge 2-443"))
      << run.out;
  EXPECT_TRUE(Contains(run.out, "invalid: 1 kind of error")) << run.out;
}

TEST(CdspCheck, ErrorsAreOneLineWithFileAndExitCode) {
  ScratchFolder folder;
  struct Case {
    std::string arguments;
    int exit_code;
    std::string message;
  };
  const std::string quad = folder.Write(
      "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const std::string bad = folder.Write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0\n");
  const std::string absent = folder.File("absent.ply");
  const std::string cases_folder = folder.path();
  const Case cases[] = {
      {"", 1, "cdsp_check: error: --input=MESH is required\n"},
      {"--input=" + quad, 2,
       "cdsp_check: error: " + quad +
           ": invalid mesh: 1 face is not a triangle (first: face 0 (line 5) "
           "has 4 "
           "vertices) (--triangulate splits them)\n"},
      {"--input=" + bad, 2,
       "cdsp_check: error: " + bad + ":4: expected three coordinates\n"},
      {"--input=" + absent, 3,
       "cdsp_check: error: " + absent +
           ": cannot open: No such file or directory\n"},
      {"--input=" + cases_folder + "/x.xyz", 3,
       "cdsp_check: error: " + cases_folder +
           "/x.xyz: unknown extension '.xyz' (cdsp reads and writes .obj, "
           ".off, .ply, .stl)\n"},
      {"--input=" + quad + " extra", 1,
       "cdsp_check: error: unexpected argument 'extra' (see --help)\n"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const ProgramRun run = RunProgram(CDSP_CHECK, c.arguments);
    EXPECT_EQ(run.exit_code, c.exit_code);
    EXPECT_EQ(run.err, c.message);
  }
  const ProgramRun split =
      RunProgram(CDSP_CHECK, "--triangulate --input=" + quad);
  EXPECT_EQ(split.exit_code, 0) << split.out;
  EXPECT_TRUE(Contains(split.out, "faces           2")) << split.out;
  // Nothing was written next to the inputs.
  EXPECT_EQ(folder.Entries(),
            (std::vector<std::string>{"bad.off", "quad.obj"}));
}

}  // namespace
}  // namespace cdsp
