// Reads a mesh through the installed cdsp package and prints its counts.
#include <cstdio>

#include "curvature/procedural_shapes.h"
#include "io/mesh_io.h"
#include "io/mesh_validation.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const cdsp::Mesh mesh = cdsp::ReadMesh(argv[1]);
  const cdsp::Mesh sphere = cdsp::Icosphere(2, 1).mesh;
  std::printf("%d %d %d %d\n", mesh.num_vertices(), mesh.num_faces(),
              cdsp::ValidateMesh(sphere).ok() ? 1 : 0, sphere.num_vertices());
  return 0;
}
