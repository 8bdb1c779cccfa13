// The real test meshes: counts, topology and validation, and a comparison
// with what OpenMesh's own reader makes of them.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>

#include "io/io_errors.h"
#include "io/mesh_io.h"
#include "io/mesh_statistics.h"
#include "io/mesh_validation.h"
#include "io/openmesh_conversion.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

struct Expected {
  const char* name;
  bool shared;  // ../shared/data/meshes, else libcgal-demo
  int vertices, faces, unreferenced, boundary_loops, genus;
};

class RealMesh : public ::testing::TestWithParam<Expected> {
 protected:
  std::string Path() const {
    return GetParam().shared ? testing::SharedMesh(GetParam().name)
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
  EXPECT_GT(stats.min_angle_degrees, 0);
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
    ::testing::Values(Expected{"bunny00.off", false, 37706, 75408, 0, 0, 0},
                      Expected{"fandisk.off", false, 6475, 12946, 0, 0, 0},
                      Expected{"bunny_3k.off", true, 3485, 6966, 0, 0, 0},
                      Expected{"bun_zipper.ply", true, 35947, 69451, 1113, 5,
                               0},
                      Expected{"fandisk.obj", true, 6475, 12946, 0, 0, 0},
                      Expected{"rocker-arm.obj", true, 10044, 20088, 0, 0, 1},
                      Expected{"igea.ply", true, 134345, 268686, 0, 0, 0},
                      Expected{"mountain.obj", true, 25600, 50562, 0, 1, 0},
                      Expected{"spot.obj", true, 2930, 5856, 0, 0, 0},
                      Expected{"torus.obj", true, 2304, 4608, 0, 0, 1}),
    [](const auto& info) {
      std::string name = info.param.name;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(RealMeshes, NonManifoldStanfordBunnyIsReported) {
  const std::string path = testing::SharedMesh("bun_zipper_res2.ply");
  try {
    ReadMesh(path);
    ADD_FAILURE() << "bun_zipper_res2.ply was accepted";
  } catch (const InvalidMeshError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].kind, MeshProblemKind::kNonManifoldEdge);
    EXPECT_EQ(e.problems()[0].count, 150);
    EXPECT_EQ(e.problems()[0].first, "edge 2-443 in faces 6382 6387 6997 7237");
  }
  // What OpenMesh makes of it: extra vertices from split fans, and none of
  // the 150 edges left non-manifold, without a word to the caller.
  OpenMeshTriangleMesh split;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(split, path));
  EXPECT_EQ(split.n_vertices(), 8969u);
  ReadOptions raw;
  raw.validate = false;
  EXPECT_EQ(ReadMesh(path, raw).num_vertices(), 8171);
}

}  // namespace
}  // namespace cdsp
