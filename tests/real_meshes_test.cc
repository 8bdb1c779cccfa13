// The real test meshes: counts, topology and validation, and a comparison
// with what OpenMesh's own reader makes of them.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <algorithm>
#include <cmath>

#include "cdsp/io/io_errors.h"
#include "cdsp/io/mesh_io.h"
#include "cdsp/io/mesh_statistics.h"
#include "cdsp/io/mesh_validation.h"
#include "cdsp/openmesh/openmesh_conversion.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

struct Expected {
  const char* name;
  bool fixture;  // tests/meshes, else libcgal-demo
  int vertices, faces, unreferenced, boundary_loops, genus;
};

class RealMesh : public ::testing::TestWithParam<Expected> {
 protected:
  std::string Path() const {
    return GetParam().fixture ? testing::FixtureMesh(GetParam().name)
                              : testing::CgalMesh(GetParam().name);
  }
};

TEST_P(RealMesh, ReadsValidWithTheDocumentedTopology) {
  const Expected& e = GetParam();
  const Mesh mesh = ReadMesh(Path());
  EXPECT_EQ(mesh.num_vertices(), e.vertices);
  EXPECT_EQ(mesh.num_faces(), e.faces);
  const MeshValidation validation = ValidateMesh(mesh);
  EXPECT_TRUE(validation.ok());
  const MeshStatistics stats = ComputeMeshStatistics(mesh);
  EXPECT_EQ(stats.unreferenced_vertices, e.unreferenced);
  EXPECT_EQ(stats.boundary_loops, e.boundary_loops);
  EXPECT_EQ(stats.connected_components, 1);
  EXPECT_EQ(stats.genus, e.genus);
  // The smallest inner angle again, by the law of cosines.
  double smallest = 180;
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) {
      const double a = (mesh.vertex(f[(k + 1) % 3]) - mesh.vertex(f[k])).norm();
      const double b = (mesh.vertex(f[(k + 2) % 3]) - mesh.vertex(f[k])).norm();
      const double c =
          (mesh.vertex(f[(k + 2) % 3]) - mesh.vertex(f[(k + 1) % 3])).norm();
      smallest = std::min(
          smallest, std::acos(std::clamp((a * a + b * b - c * c) / (2 * a * b),
                                         -1.0, 1.0)) *
                        180 / M_PI);
    }
  }
  EXPECT_NEAR(stats.min_angle_degrees, smallest, 1e-6);
}

TEST_P(RealMesh, AgreesWithOpenMeshOnValidMeshes) {
  // OpenMesh reads coordinates as 32-bit floats; cdsp reads doubles.
  const Mesh mesh = ReadMesh(Path());
  OpenMeshTriangleMesh reference;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(reference, Path()));
  const Mesh converted = FromOpenMesh(reference);
  ASSERT_EQ(converted.num_vertices(), mesh.num_vertices());
  EXPECT_TRUE(converted.faces == mesh.faces);
  double worst = 0;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    worst =
        std::max(worst, std::abs(converted.positions[i] - mesh.positions[i]) /
                            (1 + std::abs(mesh.positions[i])));
  }
  EXPECT_LT(worst, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, RealMesh,
    ::testing::Values(
        Expected{"bunny00.off", false, 37706, 75408, 0, 0, 0},
        Expected{"fandisk.off", false, 6475, 12946, 0, 0, 0},
        Expected{"cow.off", false, 2904, 5804, 0, 0, 0},
        Expected{"holes_and_isolated.ply", true, 165, 310, 5, 2, 0},
        Expected{"elephant.off", false, 2775, 5558, 0, 0, 3},
        Expected{"knot1.off", false, 3200, 6400, 0, 0, 1},
        Expected{"refined_elephant.off", false, 44460, 88928, 0, 0, 3},
        Expected{"three_peaks.off", false, 1907, 3671, 0, 1, 0},
        Expected{"camel.off", false, 9770, 19536, 0, 0, 0},
        Expected{"mushroom.off", false, 2337, 4608, 0, 1, 0}),
    [](const auto& info) {
      std::string name = info.param.name;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(RealMeshes, NonManifoldMeshIsReported) {
  // Three pages of a book on one spine: each of the spine's 3 edges lies in
  // 3 faces (one per page).
  const std::string path = testing::FixtureMesh("nonmanifold_book.off");
  try {
    ReadMesh(path);
    ADD_FAILURE() << "nonmanifold_book.off was accepted";
  } catch (const InvalidMeshError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].kind, MeshProblemKind::kNonManifoldEdge);
    EXPECT_EQ(e.problems()[0].count, 3);
    EXPECT_EQ(e.problems()[0].first, "edge 0-1 in faces 1 7 13");
  }
  // What OpenMesh makes of it: each of the third page's 6 faces gets its
  // own copies of its 3 vertices, so no edge is left non-manifold, without
  // a word to the caller.
  OpenMeshTriangleMesh split;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(split, path));
  EXPECT_EQ(split.n_vertices(), 18u + 6u * 3u);
  EXPECT_EQ(split.n_faces(), 18u);
  ReadOptions raw;
  raw.validate = false;
  EXPECT_EQ(ReadMesh(path, raw).num_vertices(), 18);
}

TEST(RealMeshes, DecimatedBunnyIsASmallerValidBunny) {
  // The reduced runs' stand-in for bunny00: same frame and genus, valid,
  // no triangle worse than the decimater's aspect-ratio bound allows.
  const Mesh bunny = ReadMesh(testing::CgalMesh("bunny00.off"));
  const Mesh small = Decimate(bunny, 3500);
  EXPECT_EQ(small.num_vertices(), 3500);
  EXPECT_TRUE(ValidateMesh(small).ok());
  const MeshStatistics before = ComputeMeshStatistics(bunny),
                       after = ComputeMeshStatistics(small);
  EXPECT_EQ(after.genus, before.genus);
  EXPECT_EQ(after.boundary_loops, 0);
  EXPECT_EQ(after.connected_components, 1);
  EXPECT_NEAR(after.bounding_box_diagonal, before.bounding_box_diagonal,
              0.01 * before.bounding_box_diagonal);
  EXPECT_NEAR(after.total_area, before.total_area, 0.02 * before.total_area);
  EXPECT_GT(after.min_angle_degrees, 5);
  EXPECT_THROW(Decimate(bunny, 3), InvalidInputError);
}

TEST(RealMeshes, Sqrt3SubdivisionTriplesTheFaces) {
  // Each √3 step adds a vertex per face and splits each face into three.
  const Mesh elephant = ReadMesh(testing::CgalMesh("elephant.off"));
  const Mesh refined = Sqrt3Subdivide(elephant, 1);
  EXPECT_EQ(refined.num_vertices(),
            elephant.num_vertices() + elephant.num_faces());
  EXPECT_EQ(refined.num_faces(), 3 * elephant.num_faces());
  EXPECT_TRUE(ValidateMesh(refined).ok());
  EXPECT_EQ(ComputeMeshStatistics(refined).genus,
            ComputeMeshStatistics(elephant).genus);
}

}  // namespace
}  // namespace cdsp
