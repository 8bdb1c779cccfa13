// Every validation case: detected, typed, and described with file and place.
#include "cdsp/io/mesh_validation.h"

#include <gtest/gtest.h>

#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

using testing::ScratchFolder;

// An OFF file with the given vertex lines and face lines.
std::string Off(const std::vector<std::string>& vertices,
                const std::vector<std::string>& faces) {
  std::string text = "OFF\n" + std::to_string(vertices.size()) + " " +
                     std::to_string(faces.size()) + " 0\n";
  for (const auto& v : vertices) text += v + "\n";
  for (const auto& f : faces) text += f + "\n";
  return text;
}

const std::vector<std::string> kSquare = {"0 0 0", "1 0 0", "1 1 0", "0 1 0"};

// Reading `content` throws InvalidMeshError naming the file and reporting
// `kind` with `count` occurrences, the first described with `first`.
void ExpectInvalid(const std::string& name, const std::string& content,
                   MeshProblemKind kind, int count, const std::string& first,
                   ReadOptions options = {}) {
  SCOPED_TRACE(name + ": " + first);
  ScratchFolder folder;
  const std::string path = folder.Write(name, content);
  try {
    ReadMesh(path, options);
    ADD_FAILURE() << "no error";
  } catch (const InvalidMeshError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(std::string(e.what()).rfind(path + ": invalid mesh: ", 0), 0u)
        << e.what();
    bool found = false;
    for (const auto& p : e.problems()) {
      if (p.kind != kind) continue;
      found = true;
      EXPECT_TRUE(p.is_error());
      EXPECT_EQ(p.count, count);
      EXPECT_EQ(p.first, first);
      EXPECT_NE(std::string(e.what()).find(p.message), std::string::npos);
    }
    EXPECT_TRUE(found) << e.what();
  }
}

TEST(Validation, NoFaces) {
  ExpectInvalid("m.off", Off(kSquare, {}), MeshProblemKind::kNoFaces, 1, "");
}

TEST(Validation, FacesThatAreNotTriangles) {
  const std::string quads = Off(kSquare, {"4 0 1 2 3", "3 0 1 2", "4 3 2 1 0"});
  ExpectInvalid("m.off", quads, MeshProblemKind::kNotATriangle, 2,
                "face 0 (line 7) has 4 vertices");
  ExpectInvalid("m.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
                MeshProblemKind::kNotATriangle, 1,
                "face 0 (line 5) has 4 vertices");
  // Asked to, the reader splits them into fans instead.
  ScratchFolder folder;
  ReadOptions triangulate;
  triangulate.triangulate = true;
  triangulate.validate = false;
  const Mesh mesh = ReadMesh(folder.Write("m.off", quads), triangulate);
  ASSERT_EQ(mesh.num_faces(), 5);
  EXPECT_EQ(mesh.faces[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.faces[1], (std::array<int, 3>{0, 2, 3}));
}

TEST(Validation, FacesWithTooFewVertices) {
  ExpectInvalid("m.off", Off(kSquare, {"3 0 1 2", "2 0 1"}),
                MeshProblemKind::kTooFewVertices, 1,
                "face 1 (line 8) has 2 vertices");
}

TEST(Validation, IndexOutOfRange) {
  ExpectInvalid("m.off", Off(kSquare, {"3 0 1 2", "3 0 2 7", "3 0 -1 2"}),
                MeshProblemKind::kIndexOutOfRange, 2,
                "face 1 (0, 2, 7) refers to vertex 7 of 4");
  ExpectInvalid("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n",
                MeshProblemKind::kIndexOutOfRange, 1,
                "face 0 (0, 1, -1) refers to vertex -1 of 3");
}

TEST(Validation, NonFiniteCoordinates) {
  ExpectInvalid(
      "m.off",
      Off({"0 0 0", "1 nan 0", "0 1 inf", "1 1 0"}, {"3 0 1 2", "3 1 3 2"}),
      MeshProblemKind::kNonFiniteCoordinate, 2, "vertex 1 at (1, nan, 0)");
  ExpectInvalid("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 -inf\nf 1 2 3\n",
                MeshProblemKind::kNonFiniteCoordinate, 1,
                "vertex 2 at (0, 1, -inf)");
}

TEST(Validation, DegenerateFaces) {
  ExpectInvalid("m.off", Off(kSquare, {"3 0 1 1", "3 0 1 2"}),
                MeshProblemKind::kRepeatedIndex, 1, "face 0 (0, 1, 1)");
  // OBJ too (OpenMesh's reader silently drops such faces).
  ExpectInvalid("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 3 1\n",
                MeshProblemKind::kRepeatedIndex, 1, "face 1 (2, 2, 0)");
  // Collinear corners, exactly and up to rounding.
  ExpectInvalid(
      "m.off",
      Off({"0 0 0", "1 0 0", "2 0 0", "0 1 0"}, {"3 0 1 2", "3 0 1 3"}),
      MeshProblemKind::kZeroArea, 1, "face 0 (0, 1, 2)");
  ExpectInvalid("m.off",
                Off({"0 0 0", "0.1 0.2 0.3", "0.7 1.4 2.1", "0 1 0"},
                    {"3 0 1 3", "3 0 2 1"}),
                MeshProblemKind::kZeroArea, 1, "face 1 (0, 2, 1)");
  // Duplicate positions make a zero-area face as well.
  ExpectInvalid(
      "m.off",
      Off({"0 0 0", "1 0 0", "1 0 0", "0 1 0"}, {"3 0 1 3", "3 0 2 1"}),
      MeshProblemKind::kZeroArea, 1, "face 1 (0, 2, 1)");
}

TEST(Validation, NeedleTrianglesAreNotDegenerate) {
  Mesh needle;
  needle.positions = {0, 0, 0, 1, 0, 0, 0.5, 1e-6, 0};
  needle.faces = {{0, 1, 2}};
  EXPECT_TRUE(ValidateMesh(needle).ok());
}

TEST(Validation, NonManifoldEdge) {
  ExpectInvalid("m.off",
                Off({"0 0 0", "1 0 0", "0 1 0", "0 -1 0", "0 0 1"},
                    {"3 0 1 2", "3 1 0 3", "3 0 1 4"}),
                MeshProblemKind::kNonManifoldEdge, 1,
                "edge 0-1 in faces 0 1 2");
}

TEST(Validation, NonManifoldVertex) {
  // Two triangles that share only vertex 0 (a bow tie).
  ExpectInvalid("m.off",
                Off({"0 0 0", "1 0 0", "1 1 0", "-1 0 0", "-1 -1 0"},
                    {"3 0 1 2", "3 0 3 4"}),
                MeshProblemKind::kNonManifoldVertex, 1,
                "vertex 0 has 2 separate fans of faces");
  // Three cones meeting at one apex count as three fans.
  Mesh cones;
  cones.positions = {0, 0, 0};
  for (int k = 0; k < 3; ++k) {
    const double z = k + 1;
    cones.positions.insert(cones.positions.end(),
                           {1, 0, z, 0, 1, z, -1, -1, z});
    const int b = 1 + 3 * k;
    cones.faces.insert(cones.faces.end(),
                       {{0, b, b + 1}, {0, b + 1, b + 2}, {0, b + 2, b}});
  }
  const MeshValidation validation = ValidateMesh(cones);
  ASSERT_EQ(validation.errors().size(), 1u);
  EXPECT_EQ(validation.errors()[0].first,
            "vertex 0 has 3 separate fans of faces");
}

TEST(Validation, InconsistentOrientation) {
  // Face 1 runs along edge 1-2 in the same direction as face 0.
  ExpectInvalid("m.off", Off(kSquare, {"3 0 1 2", "3 1 2 3"}),
                MeshProblemKind::kInconsistentOrientation, 1,
                "edge 1-2 in faces 0 1");
  ExpectInvalid("m.ply",
                "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\n"
                "property double y\nproperty double z\nelement face 2\n"
                "property list uchar int vertex_indices\nend_header\n"
                "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 3 2\n",
                MeshProblemKind::kInconsistentOrientation, 1,
                "edge 0-2 in faces 0 1");
}

TEST(Validation, UnreferencedVerticesAreAllowedAndKept) {
  ScratchFolder folder;
  const std::string path = folder.Write(
      "m.off", Off({"0 0 0", "5 5 5", "1 0 0", "0 1 0", "6 6 6"}, {"3 0 2 3"}));
  const Mesh mesh = ReadMesh(path);
  ASSERT_EQ(mesh.num_vertices(), 5);
  EXPECT_EQ(mesh.positions[3], 5);
  const MeshValidation validation = ValidateMesh(mesh);
  EXPECT_TRUE(validation.ok());
  ASSERT_EQ(validation.problems.size(), 1u);
  EXPECT_EQ(validation.problems[0].kind, MeshProblemKind::kUnreferencedVertex);
  EXPECT_FALSE(validation.problems[0].is_error());
  EXPECT_EQ(validation.problems[0].count, 2);
  EXPECT_EQ(validation.problems[0].first, "vertex 1");
}

TEST(Validation, BoundariesAndSeveralComponentsAreAllowed) {
  Mesh two_triangles;
  two_triangles.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0,
                             5, 0, 0, 6, 0, 0, 5, 1, 0};
  two_triangles.faces = {{0, 1, 2}, {3, 4, 5}};
  const MeshValidation validation = ValidateMesh(two_triangles);
  EXPECT_TRUE(validation.ok());
  EXPECT_TRUE(validation.problems.empty());
}

TEST(Validation, ReportsEveryProblemAtOnce) {
  Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 9, 9, 9};
  // Repeated index, non-manifold edge 0-1, and an unreferenced vertex 4.
  mesh.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 3}, {2, 2, 3}};
  const MeshValidation validation = ValidateMesh(mesh);
  EXPECT_FALSE(validation.ok());
  std::vector<MeshProblemKind> kinds;
  for (const auto& p : validation.problems) kinds.push_back(p.kind);
  EXPECT_EQ(kinds, (std::vector<MeshProblemKind>{
                       MeshProblemKind::kRepeatedIndex,
                       MeshProblemKind::kNonManifoldEdge,
                       MeshProblemKind::kUnreferencedVertex}));
  EXPECT_EQ(validation.errors().size(), 2u);
}

}  // namespace
}  // namespace cdsp
