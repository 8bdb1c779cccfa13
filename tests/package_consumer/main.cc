// Reads a mesh through the installed cdsp package and prints its counts.
#include <cdsp/core/procedural_shapes.h>
#include <cdsp/io/mesh_io.h>
#include <cdsp/io/mesh_validation.h>
#include <cdsp/residuals/displacement_cost_function.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const cdsp::Mesh mesh = cdsp::ReadMesh(argv[1]);
  const cdsp::Mesh sphere = cdsp::Icosphere(2, 1).mesh;
  // The residual library links (Ceres through the package).
  const cdsp::DisplacementCostFunction displacement({0, 0, 0}, 2);
  const double* position[] = {sphere.positions.data()};
  double residual[3];
  if (!displacement.Evaluate(position, residual, nullptr) ||
      residual[0] != 2 * sphere.positions[0])
    return 3;
  std::printf("%d %d %d %d\n", mesh.num_vertices(), mesh.num_faces(),
              cdsp::ValidateMesh(sphere).ok() ? 1 : 0, sphere.num_vertices());
  return 0;
}
