// The programs, run as a user runs them: output, exit codes, and files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cdsp/core/errors.h"
#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/render/image.h"
#include "cdsp/solver/option_table.h"
#include "cli/program_support.h"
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

TEST(Programs, EachKindOfErrorHasItsExitCode) {
  // Only a failed solve says the reconstruction produced nothing usable; a
  // rendering or PNG failure in a program that does not solve is a failure
  // outside the solve.
  using program::RunProgram;
  EXPECT_EQ(RunProgram("test", [] { return 0; }), program::kExitOk);
  EXPECT_EQ(RunProgram("test", []() -> int { throw InvalidInputError("bad"); }),
            program::kExitInvalidInput);
  EXPECT_EQ(
      RunProgram("test", []() -> int { throw IoError("x.off", "missing"); }),
      program::kExitFileSystem);
  EXPECT_EQ(
      RunProgram("test", []() -> int { throw InsufficientMemoryError("big"); }),
      program::kExitInternal);
  EXPECT_EQ(RunProgram("test", []() -> int { throw SolverError("folded"); }),
            program::kExitSolverFailed);
  EXPECT_EQ(
      RunProgram("test", []() -> int { throw Error("PNG encoder failed"); }),
      program::kExitInternal);
}

TEST(CdspCheck, VersionNamesOpenBlas) {
  const ProgramRun run = RunProgram(CDSP_CHECK, "--version");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.rfind("cdsp_check version " CDSP_VERSION "\n", 0), 0u)
      << run.out;
  EXPECT_TRUE(Contains(run.out, "BLAS (dgemm_): ")) << run.out;
  EXPECT_TRUE(Contains(run.out, "openblas")) << run.out;
}

TEST(CdspCheck, ValidMeshWithHolesAndIsolatedVertices) {
  const std::string path = testing::FixtureMesh("holes_and_isolated.ply");
  const std::string before = FileBytes(path);
  const ProgramRun run = RunProgram(CDSP_CHECK, "--input=" + Quote(path));
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "vertices        165 (5 unreferenced)"))
      << run.out;
  EXPECT_TRUE(Contains(run.out, "boundary        10 edges in 2 loops"))
      << run.out;
  EXPECT_TRUE(Contains(run.out, "genus           0")) << run.out;
  EXPECT_TRUE(Contains(run.out, "note: 5 unreferenced vertices")) << run.out;
  EXPECT_TRUE(Contains(run.out, "\nvalid\n")) << run.out;
  EXPECT_EQ(FileBytes(path), before);
}

TEST(CdspCheck, OriginalGivesTheShapeSanityOfAResult) {
  // The elephant with one vertex flung 20 of its edge lengths out: the
  // shape sanity names it; against a mesh of other faces it is refused.
  const std::string input = testing::CgalMesh("elephant.off");
  Mesh flung = ReadMesh(input);
  const int v = 100;
  flung.vertex(v) *= 1.0 + 20 * 0.01;  // the elephant's edges: about 0.01
  const testing::ScratchFolder folder;
  const std::string result = folder.File("flung.off");
  WriteMesh(result, flung);
  ProgramRun run = RunProgram(
      CDSP_CHECK, "--input=" + Quote(result) + " --original=" + Quote(input));
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "roughness        max ")) << run.out;
  EXPECT_TRUE(Contains(run.out, "(vertex 100), 1 vertices over 5")) << run.out;
  run = RunProgram(CDSP_CHECK, "--input=" + Quote(result) + " --original=" +
                                   Quote(testing::CgalMesh("knot1.off")));
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_TRUE(Contains(run.err, "--original must be the mesh it was rebuilt"))
      << run.err;
}

TEST(CdspCheck, NonManifoldMeshFails) {
  const ProgramRun run = RunProgram(
      CDSP_CHECK,
      "--input=" + Quote(testing::FixtureMesh("nonmanifold_book.off")));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(Contains(
      run.out, "error: 3 non-manifold edges (first: edge 0-1 in faces 1 7 13)"))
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
  const std::string input = testing::CgalMesh("elephant.off");
  const ProgramRun run =
      RunProgram(CDSP_CURVATURE,
                 "--input=" + Quote(input) + " --out=" + Quote(folder.path()) +
                     " --scale=2 --width=120 --height=90 --plot=k1");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_TRUE(Contains(run.out, "2775 vertices")) << run.out;
  EXPECT_TRUE(Contains(run.out, "  k1  min")) << run.out;
  EXPECT_EQ(folder.Entries(),
            (std::vector<std::string>{
                "elephant_curvature.csv", "elephant_curvature.ply",
                "elephant_curvature.png", "elephant_histogram.svg"}));
  const std::string csv = FileBytes(folder.File("elephant_curvature.csv"));
  EXPECT_EQ(csv.rfind("vertex,k1,k2,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2775 + 1);
  VertexAttributes attributes;
  const Mesh plot =
      ReadMesh(folder.File("elephant_curvature.ply"), {}, &attributes);
  EXPECT_EQ(plot.num_vertices(), 2775);
  EXPECT_EQ(attributes.colors.size(), 2775u);
  ASSERT_EQ(attributes.scalars.size(), 4u);
  EXPECT_EQ(attributes.scalars[0].name, "k1");
  const RgbImage image =
      DecodePng(FileBytes(folder.File("elephant_curvature.png")));
  EXPECT_EQ(image.width, 120);
  EXPECT_EQ(image.height, 90);
  EXPECT_EQ(FileBytes(folder.File("elephant_histogram.svg")).rfind("<svg", 0),
            0u);
}

TEST(CdspCurvature, BadInputWritesNothing) {
  testing::ScratchFolder folder;
  const std::string out = " --out=" + Quote(folder.path());
  const std::string elephant = Quote(testing::CgalMesh("elephant.off"));
  struct Case {
    std::string arguments;
    int exit_code;
    std::string fragment;
  };
  const Case cases[] = {
      {"--input=" + Quote(testing::FixtureMesh("nonmanifold_book.off")) + out,
       2, "3 non-manifold edges"},
      {"--input=" + elephant + " --scale=2 --radius=1" + out, 1,
       "give --scale or --radius, not both"},
      {"--input=" + elephant + " --plot=curl" + out, 2,
       "--plot must be k1, k2, mean or gaussian"},
      {"--input=" + elephant + " --out=" + Quote(folder.File("missing")), 3,
       "cannot write"},
      {"--input=" + elephant + " --width=0" + out, 2, "image size"},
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
  return at == std::string::npos ? 0
                                 : std::stod(json.substr(at + key.size() + 3));
}

TEST(CdspEdit, ClampsAnElephantEndToEnd) {
  testing::ScratchFolder folder;
  const std::string input = testing::CgalMesh("elephant.off");
  const std::string before = FileBytes(input);
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(input) +
                     " --output=" + Quote(folder.File("out.ply")) +
                     " --report=" + Quote(folder.File("report.json")) +
                     " --plots=" + Quote(folder.path()) +
                     " --op=clamp --min=-38 --max=100 --fix_below=y:-0.45 "
                     "--max_outer_iterations=2"
                     " --max_lm_iterations=10 --threads=1");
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
  // What it printed is what it wrote.
  char printed[32];
  std::snprintf(printed, sizeof printed, "sigma %.4f,", sigma);
  EXPECT_TRUE(Contains(run.out, printed)) << printed << "\n" << run.out;
  EXPECT_EQ(JsonNumber(report, "vertices"), 2775);
  EXPECT_EQ(JsonNumber(report, "flipped_faces"), 0);
  EXPECT_GE(JsonNumber(report, "lm_iterations"),
            JsonNumber(report, "outer_iterations"));
  EXPECT_GT(JsonNumber(report, "fixed_vertices"), 0);
  // Fixed vertices (y < −0.45) did not move.
  for (int v = 0; v < original.num_vertices(); ++v)
    if (original.vertex(v).y() < -0.45) {
      EXPECT_EQ(result.vertex(v), original.vertex(v)) << v;
    }
  for (const char* name :
       {"elephant_before.png", "elephant_after.png", "elephant_original.png",
        "elephant_target.png", "elephant_achieved.png", "elephant_original.ply",
        "elephant_target.ply", "elephant_achieved.ply"})
    EXPECT_TRUE(testing::FileExists(folder.File(name))) << name;
  // The strip: five labeled 320-pixel panels in a row, 8 pixels apart.
  const RgbImage strip =
      DecodePng(FileBytes(folder.File("elephant_strip.png")));
  EXPECT_EQ(strip.width, 5 * 320 + 6 * 8);
  EXPECT_GT(strip.height, 320);
  // before and after share one view: the renders differ, but not in size.
  const RgbImage before_render =
      DecodePng(FileBytes(folder.File("elephant_before.png")));
  const RgbImage after_render =
      DecodePng(FileBytes(folder.File("elephant_after.png")));
  EXPECT_EQ(before_render.width, after_render.width);
  EXPECT_NE(before_render.pixels, after_render.pixels);
}

TEST(CdspEdit, AResultFarShortOfItsTargetsIsAWarningAndWithStrictAnExitCode) {
  testing::ScratchFolder folder;
  const std::string input = testing::CgalMesh("elephant.off");
  // One outer iteration of tiny steps: σ stays near 0.
  const std::string args = "--input=" + Quote(input) +
                           " --output=" + Quote(folder.File("out.off")) +
                           " --report=" + Quote(folder.File("report.json")) +
                           " --op=scale --factor=0.5 --max_outer_iterations=1"
                           " --initial_trust_radius=1e-6 --threads=1";
  const ProgramRun lenient = RunProgram(CDSP_EDIT, args);
  ASSERT_EQ(lenient.exit_code, 0) << lenient.out << lenient.err;
  EXPECT_TRUE(Contains(lenient.out, "warning: the solve fell short: sigma "))
      << lenient.out;
  EXPECT_TRUE(Contains(FileBytes(folder.File("report.json")),
                       "\"shortfall\":\"sigma "));
  const ProgramRun strict = RunProgram(CDSP_EDIT, args + " --strict");
  EXPECT_EQ(strict.exit_code, program::kExitShortfall) << strict.out;
  EXPECT_TRUE(testing::FileExists(folder.File("out.off")));
  // A solve that reaches its targets passes --strict.
  const ProgramRun reached = RunProgram(
      CDSP_EDIT, "--input=" + Quote(input) +
                     " --output=" + Quote(folder.File("out.off")) +
                     " --op=scale --factor=0.5 --threads=1 --strict");
  EXPECT_EQ(reached.exit_code, 0) << reached.out << reached.err;
  EXPECT_FALSE(Contains(reached.out, "fell short")) << reached.out;
}

// A poor mesh (a corner of 0.07°): on its own triangles the fold guard and
// the walls refuse nearly every step; auto solves again on a remeshed copy,
// and says so.
TEST(CdspEdit, AnInputWhoseTrianglesStallTheSolveIsSolvedAgainRemeshed) {
  testing::ScratchFolder folder;
  const std::string input = testing::CgalMesh("ChineseDragon-10kv.off");
  const std::string args = "--input=" + Quote(input) +
                           " --output=" + Quote(folder.File("out.off")) +
                           " --report=" + Quote(folder.File("report.json")) +
                           " --op=enhance --max_outer_iterations=4 --threads=1";
  const ProgramRun kept = RunProgram(CDSP_EDIT, args + " --remesh=off");
  ASSERT_EQ(kept.exit_code, 0) << kept.out << kept.err;
  const nlohmann::json stalled =
      nlohmann::json::parse(FileBytes(folder.File("report.json")));
  EXPECT_TRUE(stalled["stalled_by_triangles"].get<bool>());
  EXPECT_LT(stalled["sigma"].get<double>(), 0.5);
  EXPECT_FALSE(stalled["remesh"]["used"].get<bool>());
  EXPECT_EQ(ReadMesh(folder.File("out.off")).num_vertices(),
            ReadMesh(input).num_vertices());

  const ProgramRun remeshed = RunProgram(CDSP_EDIT, args);  // auto
  ASSERT_EQ(remeshed.exit_code, 0) << remeshed.out << remeshed.err;
  EXPECT_TRUE(Contains(remeshed.out, "stalled the solve")) << remeshed.out;
  const nlohmann::json report =
      nlohmann::json::parse(FileBytes(folder.File("report.json")));
  EXPECT_TRUE(report["remesh"]["used"].get<bool>());
  EXPECT_LT(report["remesh"]["first_sigma"].get<double>(), 0.5);
  EXPECT_GT(report["remesh"]["smallest_angle_degrees"].get<double>(), 20);
  EXPECT_GT(report["sigma"].get<double>(), 0.9);
  EXPECT_FALSE(report["stalled_by_triangles"].get<bool>());
  // The output is the remeshed copy's shape.
  EXPECT_EQ(ReadMesh(folder.File("out.off")).num_vertices(),
            report["remesh"]["vertices"].get<int>());
  EXPECT_EQ(report["vertices"], report["remesh"]["vertices"]);

  // Vertex ids do not survive remeshing.
  const std::string ids = folder.Write("ids.txt", "1 2 3\n");
  const ProgramRun refused =
      RunProgram(CDSP_EDIT, args + " --remesh=on --fix_vertices=" + Quote(ids));
  EXPECT_EQ(refused.exit_code, program::kExitUsage) << refused.out;
  EXPECT_TRUE(Contains(refused.err, "--remesh=on changes the vertices"))
      << refused.err;
  const std::string spec = folder.Write(
      "spec.json",
      R"({"edits": [{"op": "scale", "factor": 0.5,
                     "region": {"vertices": [1, 2, 3]}}]})");
  const ProgramRun by_spec = RunProgram(
      CDSP_EDIT, "--input=" + Quote(input) + " --output=" +
                     Quote(folder.File("out.off")) + " --spec=" + Quote(spec) +
                     " --remesh=on");
  EXPECT_EQ(by_spec.exit_code, program::kExitInvalidInput) << by_spec.out;
  EXPECT_TRUE(Contains(by_spec.err, "a region names vertices by id"))
      << by_spec.err;
}

// The option table's rows are the solving programs' flags, with their
// earlier names; an earlier name sets the option as its own does.
TEST(CdspEdit, EveryOptionIsAFlagAndTheEarlierNamesStillWork) {
  // gflags wraps the help: compare with runs of white space as one space.
  auto words = [](const std::string& text) {
    std::string joined;
    for (char c : text) {
      const bool space = std::isspace(static_cast<unsigned char>(c));
      if (!space || (!joined.empty() && joined.back() != ' '))
        joined += space ? ' ' : c;
    }
    return joined;
  };
  const std::string help =
      words(RunProgram(CDSP_EDIT, "--helpmatch=solver_flags").out);
  for (const OptionDefinition& o : OptionDefinitions()) {
    EXPECT_TRUE(Contains(help, "-" + o.name + " (" + words(o.help)))
        << o.name << "\n"
        << help;
    for (const std::string& alias : o.aliases)
      EXPECT_TRUE(Contains(help, "-" + alias + " (")) << alias;
  }
  testing::ScratchFolder folder;
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(testing::CgalMesh("elephant.off")) +
                     " --output=" + Quote(folder.File("out.off")) +
                     " --report=" + Quote(folder.File("report.json")) +
                     " --op=scale --factor=0.9 --outer_iterations=1"
                     " --floor_angle=20 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string report = FileBytes(folder.File("report.json"));
  EXPECT_EQ(JsonNumber(report, "max_outer_iterations"), 1);
  EXPECT_EQ(JsonNumber(report, "floor_angle_degrees"), 20);
  EXPECT_EQ(JsonNumber(report, "outer_iterations"), 1);
}

// One edit and one fixed set give one result, whichever program runs it:
// cdsp_reproduce's reduced Figure 2 (κ1 → 2κ1 on the blob, its lowest 5 %
// fixed, 8 outer iterations of at most 8 LM iterations) and cdsp_edit with
// the same edit, selection and options reach the same σ and positions.
TEST(CdspEdit, GivesCdspReproducesResultForTheSameEditAndFixedSet) {
  testing::ScratchFolder folder;
  const ProgramRun reproduce =
      RunProgram(CDSP_REPRODUCE, "--out=" + Quote(folder.path()) +
                                     " --reduced --only=fig2_k1_double");
  ASSERT_EQ(reproduce.exit_code, 0) << reproduce.err;
  const ProgramRun edit = RunProgram(
      CDSP_EDIT,
      "--input=" + Quote(testing::CgalMesh("blobby.off")) +
          " --output=" + Quote(folder.File("edit.ply")) +
          " --report=" + Quote(folder.File("edit.json")) +
          " --op=scale --factor=2 --which=k1 --fix_lowest=5"
          " --max_outer_iterations=8 --max_lm_iterations=8"
          " --min_sigma_gain=1e-4 --metric_continuation_floor=0.03 --quiet");
  ASSERT_EQ(edit.exit_code, 0) << edit.err;
  const std::string summary = FileBytes(folder.File("summary.json"));
  const std::string report = FileBytes(folder.File("edit.json"));
  EXPECT_EQ(JsonNumber(summary, "sigma"), JsonNumber(report, "sigma"));
  EXPECT_EQ(JsonNumber(summary, "fixed_vertices"),
            JsonNumber(report, "fixed_vertices"));
  EXPECT_GT(JsonNumber(report, "fixed_vertices"), 0);
  EXPECT_EQ(ReadMesh(folder.File("fig2_k1_double.ply")).positions,
            ReadMesh(folder.File("edit.ply")).positions);
}

TEST(CdspEdit, SoftMetricDoesNotFoldFaces) {
  // With a metric weight of 100 this clamp folded 8 faces before the
  // orientation guard; now no accepted step folds one.
  testing::ScratchFolder folder;
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(testing::CgalMesh("elephant.off")) +
                     " --output=" + Quote(folder.File("out.off")) +
                     " --report=" + Quote(folder.File("r.json")) +
                     " --op=clamp --min=-38 --max=100 --fix_below=y:-0.45 "
                     "--metric_weight=100 --threads=1 --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(JsonNumber(FileBytes(folder.File("r.json")), "flipped_faces"), 0);
}

TEST(CdspEdit, EveryEditReachesItsScoreOnTheElephant) {
  // σ with the default settings, base fixed. The bounds are 0.05 below the
  // values measured when they were set (docs/solver.md); a fall below one
  // is a regression.
  struct Case {
    const char* flags;
    double bound;
  };
  const Case cases[] = {
      {"--op=scale --which=k1 --factor=2", 0.90},
      {"--op=set --which=k1 --value=40", 0.67},
      {"--op=set --which=k2 --value=0", 0.87},
      {"--op=negate --which=k2", 0.77},
      {"--op=clamp --min=-38 --max=100", 0.93},
      {"--op=enhance --lambda=0.5", 0.91},
      {"--op=cross_scale --coarse_scale=4", 0.89},
      {"--op=bilateral", 0.87},
      {"--op=tensor_bilateral", 0.89},
      {"--op=laplacian", 0.89},
  };
  // Under AddressSanitizer every third edit: each solve there costs ten.
  const std::size_t stride = testing::kUnderSanitizer ? 3 : 1;
  for (std::size_t i = 0; i < std::size(cases); i += stride) {
    const Case& c = cases[i];
    SCOPED_TRACE(c.flags);
    testing::ScratchFolder folder;
    const ProgramRun run = RunProgram(
        CDSP_EDIT, "--input=" + Quote(testing::CgalMesh("elephant.off")) +
                       " --output=" + Quote(folder.File("out.off")) +
                       " --report=" + Quote(folder.File("r.json")) +
                       " --fix_below=y:-0.45 --quiet " + c.flags);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_GE(JsonNumber(FileBytes(folder.File("r.json")), "sigma"), c.bound);
  }
}

TEST(CdspEdit, SpecFileWithTwoScalesAndARegion) {
  testing::ScratchFolder folder;
  const std::string spec = folder.Write("spec.json",
                                        R"({"scales": [
            {"scale": 0},
            {"scale": 3, "region": {"center": [0, 0.3, 0], "radius": 0.2},
             "edits": [{"op": "scale", "which": "both", "factor": 0.5}]}]})");
  const ProgramRun run = RunProgram(
      CDSP_EDIT, "--input=" + Quote(testing::CgalMesh("elephant.off")) +
                     " --output=" + Quote(folder.File("out.off")) +
                     " --report=" + Quote(folder.File("r.json")) +
                     " --spec=" + Quote(spec) +
                     " --fix_below=y:-0.45 --max_outer_iterations=2 --quiet");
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
      {R"({"scales": [{"scale": 0, "edits": [{"op": "twist"}]}]})",
       "the edit must be"},
      {R"({"scales": [{"scale": 0, "region": {"vertices": [99999]}}]})",
       "vertex 99999 does not exist"},
      {R"({"scales": []})", "no scales"},
  };
  for (const Case& c : bad) {
    SCOPED_TRACE(c.text);
    testing::ScratchFolder empty;
    const ProgramRun failed = RunProgram(
        CDSP_EDIT, "--input=" + Quote(testing::CgalMesh("elephant.off")) +
                       " --output=" + Quote(empty.File("out.off")) +
                       " --spec=" + Quote(empty.Write("s.json", c.text)));
    EXPECT_EQ(failed.exit_code, 2) << failed.err;
    EXPECT_TRUE(Contains(failed.err, c.fragment)) << failed.err;
    EXPECT_TRUE(Contains(failed.err, "s.json")) << failed.err;
    EXPECT_EQ(empty.Entries(), std::vector<std::string>{"s.json"});
  }
}

TEST(CdspEdit, RefusesBadRequestsAndWritesNothing) {
  testing::ScratchFolder folder;
  const std::string copy =
      folder.Write("in.off", FileBytes(testing::CgalMesh("elephant.off")));
  const std::string before = FileBytes(copy);
  const std::string in = " --input=" + Quote(copy);
  const std::string out = " --output=" + Quote(folder.File("out.off"));
  struct Case {
    std::string arguments;
    int exit_code;
    std::string fragment;
  };
  const Case cases[] = {
      {in + " --output=" + Quote(copy) + " --op=clamp", 1,
       "never overwrites its input"},
      {in + out, 1, "--input, --output and --op (or --spec) are required"},
      {in + out + " --op=clamp --spec=x.json", 1,
       "give --op or --spec, not both"},
      {in + out + " --op=twist", 2, "the edit must be"},
      {in + out + " --op=clamp --min=2 --max=1", 2, "clamp: the lower bound"},
      {in + out + " --op=clamp --fix_below=w:1", 2,
       "--fix_below must be AXIS:VALUE"},
      {in + out + " --op=scale --factor=0.5 --metric=rigid", 2,
       "--metric must be"},
      {in + out + " --op=negate --principal_rule=closest", 2,
       "--principal_rule must be tangent_plane, normal_eigenvector or "
       "smallest_eigenvalue, not 'closest'"},
      {in + " --output=" + Quote(folder.File("out.xyz")) + " --op=negate", 3,
       "unknown extension"},
      {in + out +
           " --op=set --region_vertices=" + Quote(folder.File("missing.txt")),
       3, "cannot open"},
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
