#include "cdsp/openmesh/openmesh_conversion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/io/mesh_statistics.h"

namespace cdsp {
namespace {

TEST(OpenMeshConversion, RoundTripKeepsIndicesAndDoubles) {
  Mesh mesh = Torus(3, 1, 12, 8).mesh;
  mesh.positions[0] = 1.0 / 3.0;
  const Mesh back = FromOpenMesh(ToOpenMesh(mesh));
  EXPECT_TRUE(back.positions == mesh.positions);
  EXPECT_TRUE(back.faces == mesh.faces);
}

TEST(OpenMeshConversion, RefusesWhatOpenMeshCannotHold) {
  Mesh fan;
  fan.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
  fan.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};  // edge 0-1 in three faces
  EXPECT_THROW(ToOpenMesh(fan), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
