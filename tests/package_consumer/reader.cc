// Reads a mesh with nothing but cdsp::io and prints its counts.
#include <cdsp/io/mesh_io.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const cdsp::Mesh mesh = cdsp::ReadMesh(argv[1]);
  std::printf("%d %d\n", mesh.num_vertices(), mesh.num_faces());
  return 0;
}
