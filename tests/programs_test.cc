// The programs, run as a user runs them: output, exit codes, and files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "io/image.h"
#include "io/mesh_io.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

using testing::FileBytes;
using testing::ProgramRun;
using testing::Quote;
using testing::RunProgram;
using testing::ScratchFolder;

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

namespace cdsp {
namespace {

TEST(CdspCurvature, WritesTableMeshPictureAndHistogram) {
  testing::ScratchFolder folder;
  const std::string input = testing::SharedMesh("bunny_3k.off");
  const ProgramRun run = RunProgram(
      CDSP_CURVATURE, "--input=" + Quote(input) + " --out=" + Quote(folder.path()) +
                          " --scale=2 --width=120 --height=90 --plot=k1");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "3485 vertices")) << run.out;
  EXPECT_TRUE(Contains(run.out, "  k1  min")) << run.out;
  EXPECT_EQ(folder.Entries(), (std::vector<std::string>{"bunny_3k_curvature.csv", "bunny_3k_curvature.ply",
                                                        "bunny_3k_curvature.png", "bunny_3k_histogram.svg"}));
  const std::string csv = FileBytes(folder.File("bunny_3k_curvature.csv"));
  EXPECT_EQ(csv.rfind("vertex,k1,k2,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3485 + 1);
  VertexAttributes attributes;
  const Mesh plot = ReadMesh(folder.File("bunny_3k_curvature.ply"), {}, &attributes);
  EXPECT_EQ(plot.num_vertices(), 3485);
  EXPECT_EQ(attributes.colors.size(), 3485u);
  ASSERT_EQ(attributes.scalars.size(), 4u);
  EXPECT_EQ(attributes.scalars[0].name, "k1");
  const RgbImage image = DecodePng(FileBytes(folder.File("bunny_3k_curvature.png")));
  EXPECT_EQ(image.width, 120);
  EXPECT_EQ(image.height, 90);
  EXPECT_EQ(FileBytes(folder.File("bunny_3k_histogram.svg")).rfind("<svg", 0), 0u);
}

TEST(CdspCurvature, BadInputWritesNothing) {
  testing::ScratchFolder folder;
  const std::string out = " --out=" + Quote(folder.path());
  const std::string bunny = Quote(testing::SharedMesh("bunny_3k.off"));
  struct Case {
    std::string arguments;
    int exit_code;
    std::string fragment;
  };
  const Case cases[] = {
      {"--input=" + Quote(testing::SharedMesh("bun_zipper_res2.ply")) + out, 2, "150 non-manifold edges"},
      {"--input=" + bunny + " --scale=2 --radius=1" + out, 1, "give --scale or --radius, not both"},
      {"--input=" + bunny + " --plot=curl" + out, 2, "--plot must be k1, k2, mean or gaussian"},
      {"--input=" + bunny + " --out=" + Quote(folder.File("missing")), 3, "cannot write"},
      {"--input=" + bunny + " --width=0" + out, 2, "image size"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const ProgramRun run = RunProgram(CDSP_CURVATURE, c.arguments);
    EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
    EXPECT_TRUE(Contains(run.err, c.fragment)) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_TRUE(folder.Entries().empty());
  }
}

}  // namespace
}  // namespace cdsp

namespace cdsp {
namespace {

// The number after "key": in a JSON text (top-level keys are unique here).
double JsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\":");
  EXPECT_NE(at, std::string::npos) << key;
  return at == std::string::npos ? 0 : std::stod(json.substr(at + key.size() + 3));
}

TEST(CdspEdit, ClampsABunnyEndToEnd) {
  testing::ScratchFolder folder;
  const std::string input = testing::SharedMesh("bunny_3k.off");
  const std::string before = FileBytes(input);
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(input) + " --output=" + Quote(folder.File("out.ply")) +
                     " --report=" + Quote(folder.File("report.json")) + " --plots=" + Quote(folder.path()) +
                     " --op=clamp --min=-50 --max=100 --fix_below=y:0.04 --outer_iterations=2"
                     " --lm_iterations=10 --threads=1");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "sigma ")) << run.out;
  EXPECT_EQ(FileBytes(input), before);
  const Mesh result = ReadMesh(folder.File("out.ply"));
  const Mesh original = ReadMesh(input);
  EXPECT_EQ(result.num_vertices(), original.num_vertices());
  EXPECT_EQ(result.faces, original.faces);
  const std::string report = FileBytes(folder.File("report.json"));
  const double sigma = JsonNumber(report, "sigma");
  EXPECT_GT(sigma, 0.3);
  EXPECT_LE(sigma, 1);
  EXPECT_EQ(JsonNumber(report, "vertices"), 3485);
  EXPECT_EQ(JsonNumber(report, "flipped_faces"), 0);
  EXPECT_GE(JsonNumber(report, "lm_iterations"), JsonNumber(report, "outer_iterations"));
  EXPECT_GT(JsonNumber(report, "fixed_vertices"), 0);
  // Fixed vertices (y < 0.04) did not move.
  for (int v = 0; v < original.num_vertices(); ++v)
    if (original.vertex(v).y() < 0.04) {
      EXPECT_EQ(result.vertex(v), original.vertex(v)) << v;
    }
  for (const char* name : {"bunny_3k_original.png", "bunny_3k_target.png", "bunny_3k_achieved.png",
                           "bunny_3k_achieved.ply"})
    EXPECT_TRUE(testing::FileExists(folder.File(name))) << name;
}

TEST(CdspEdit, SoftMetricDoesNotFoldFaces) {
  // With a metric weight of 100 this clamp folded 8 faces before the
  // orientation guard; now no accepted step folds one.
  testing::ScratchFolder folder;
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(testing::SharedMesh("bunny_3k.off")) + " --output=" +
                     Quote(folder.File("out.off")) + " --report=" + Quote(folder.File("r.json")) +
                     " --op=clamp --min=-50 --max=100 --fix_below=y:0.04 --metric_weight=100 --threads=1 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(JsonNumber(FileBytes(folder.File("r.json")), "flipped_faces"), 0);
}

TEST(CdspEdit, EveryEditReachesItsScoreOnBunny3k) {
  // σ after two outer iterations with the default weights, base fixed. The
  // bounds are 0.05 below the values measured when they were set
  // (docs/solver.md); a fall below one is a regression.
  struct Case {
    const char* flags;
    double bound;
  };
  const Case cases[] = {
      {"--op=scale --which=k1 --factor=2", 0.47},    {"--op=set --which=k1 --value=100", 0.41},
      {"--op=set --which=k2 --value=0", 0.62},        {"--op=negate --which=k2", 0.43},
      {"--op=clamp --min=-50 --max=100", 0.60},       {"--op=enhance --lambda=0.5", 0.63},
      {"--op=cross_scale --coarse_scale=4", 0.64},    {"--op=bilateral", 0.58},
      {"--op=laplacian", 0.57},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.flags);
    testing::ScratchFolder folder;
    const ProgramRun run = RunProgram(
        CDSP_EDIT, "--input=" + Quote(testing::SharedMesh("bunny_3k.off")) + " --output=" +
                       Quote(folder.File("out.off")) + " --report=" + Quote(folder.File("r.json")) +
                       " --fix_below=y:0.04 --outer_iterations=2 --quiet " + c.flags);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_GE(JsonNumber(FileBytes(folder.File("r.json")), "sigma"), c.bound);
  }
}

TEST(CdspEdit, SpecFileWithTwoScalesAndARegion) {
  testing::ScratchFolder folder;
  const std::string spec = folder.Write(
      "spec.json",
      R"({"scales": [
            {"scale": 0},
            {"scale": 3, "region": {"center": [0, 0.1, 0], "radius": 0.04},
             "edits": [{"op": "scale", "which": "both", "factor": 0.5}]}]})");
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(testing::SharedMesh("bunny_3k.off")) + " --output=" +
                     Quote(folder.File("out.off")) + " --report=" + Quote(folder.File("r.json")) +
                     " --spec=" + Quote(spec) + " --fix_below=y:0.04 --outer_iterations=2 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string report = FileBytes(folder.File("r.json"));
  // The kept fine scale has no σ (its targets are the original); the
  // coarse one moved.
  EXPECT_TRUE(Contains(report, "\"sigma_per_scale\":[null,")) << report;
  EXPECT_GT(JsonNumber(report, "sigma"), 0.1);
  struct Case {
    std::string text;
    std::string fragment;
  };
  const Case bad[] = {
      {R"({"scales": [{"scale": 0, "edits": [{"op": "scale", "factr": 2}]}]})",
       "scales[0].edits[0]: unknown key 'factr'"},
      {R"({"scales": [)", "parse error"},
      {R"({"scales": [{"scale": 0, "edits": [{"op": "twist"}]}]})", "the edit must be"},
      {R"({"scales": [{"scale": 0, "region": {"vertices": [99999]}}]})", "vertex 99999 does not exist"},
      {R"({"scales": []})", "no scales"},
  };
  for (const Case& c : bad) {
    SCOPED_TRACE(c.text);
    testing::ScratchFolder empty;
    const ProgramRun failed = RunProgram(
        CDSP_EDIT, "--input=" + Quote(testing::SharedMesh("bunny_3k.off")) + " --output=" +
                       Quote(empty.File("out.off")) + " --spec=" + Quote(empty.Write("s.json", c.text)));
    EXPECT_EQ(failed.exit_code, 2) << failed.err;
    EXPECT_TRUE(Contains(failed.err, c.fragment)) << failed.err;
    EXPECT_TRUE(Contains(failed.err, "s.json")) << failed.err;
    EXPECT_EQ(empty.Entries(), std::vector<std::string>{"s.json"});
  }
}

TEST(CdspEdit, RefusesBadRequestsAndWritesNothing) {
  testing::ScratchFolder folder;
  const std::string copy = folder.Write("in.off", FileBytes(testing::SharedMesh("bunny_3k.off")));
  const std::string before = FileBytes(copy);
  const std::string in = " --input=" + Quote(copy);
  const std::string out = " --output=" + Quote(folder.File("out.off"));
  struct Case {
    std::string arguments;
    int exit_code;
    std::string fragment;
  };
  const Case cases[] = {
      {in + " --output=" + Quote(copy) + " --op=clamp", 1, "never overwrites its input"},
      {in + out, 1, "--input, --output and --op (or --spec) are required"},
      {in + out + " --op=clamp --spec=x.json", 1, "give --op or --spec, not both"},
      {in + out + " --op=twist", 2, "the edit must be"},
      {in + out + " --op=clamp --min=2 --max=1", 2, "clamp: the lower bound"},
      {in + out + " --op=clamp --fix_below=w:1", 2, "--fix_below must be AXIS:VALUE"},
      {in + out + " --op=scale --factor=0.5 --metric=rigid", 2, "--metric must be"},
      {in + " --output=" + Quote(folder.File("out.xyz")) + " --op=negate", 3, "unknown extension"},
      {in + out + " --op=set --region_vertices=" + Quote(folder.File("missing.txt")), 3, "cannot open"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const ProgramRun run = RunProgram(CDSP_EDIT, c.arguments);
    EXPECT_EQ(run.exit_code, c.exit_code) << run.err;
    EXPECT_TRUE(Contains(run.err, c.fragment)) << run.err;
    EXPECT_EQ(folder.Entries(), std::vector<std::string>{"in.off"});
  }
  EXPECT_EQ(FileBytes(copy), before);
}

}  // namespace
}  // namespace cdsp
