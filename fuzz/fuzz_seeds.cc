// cdsp_fuzz_seeds FOLDER: writes small meshes in every format and encoding,
// the fuzzers' starting corpora (scripts/sanitize.sh adds the small test
// meshes): closed, open, with a hole, quads, and a mesh of one triangle.
#include <cstdio>
#include <string>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/io/file_access.h"
#include "cdsp/io/mesh_io.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: cdsp_fuzz_seeds FOLDER\n");
    return 1;
  }
  const std::string folder = argv[1];
  cdsp::Mesh triangle;
  triangle.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  triangle.faces = {{0, 1, 2}};
  const struct {
    const char* name;
    cdsp::Mesh mesh;
  } shapes[] = {
      {"icosphere", cdsp::Icosphere(1, 1).mesh},
      {"torus", cdsp::Torus(2, 0.7, 8, 5).mesh},
      {"cylinder", cdsp::OpenCylinder(1, 2, 8, 3).mesh},
      {"bump", cdsp::HeightField(cdsp::GaussianBump(0.5, 0.4), 1, 6).mesh},
      {"triangle", triangle},
  };
  try {
    for (const auto& shape : shapes) {
      for (const char* extension : {".obj", ".off", ".ply", ".stl"}) {
        const std::string path = folder + "/" + shape.name + extension;
        cdsp::WriteMesh(path, shape.mesh);
        const std::string format = extension;
        if (format == ".ply" || format == ".stl") {
          cdsp::WriteOptions binary;
          binary.binary = true;
          cdsp::WriteMesh(folder + "/" + shape.name + "_binary" + extension,
                          shape.mesh, binary);
        }
      }
    }
    // Polygons, for the readers' triangulation.
    cdsp::WriteFileAtomically(folder + "/quads.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv "
                              "2 1 0\nf 1 2 3 4\nf 2 5 6 3\n");
    cdsp::WriteFileAtomically(
        folder + "/quads.off",
        "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n"
        "4 0 1 2 3\n4 1 4 5 2\n");
    // Edit specs, for fuzz_spec (its mesh is its own).
    cdsp::WriteFileAtomically(
        folder + "/spec_scales.json",
        R"({"scales": [{"scale": 0, "edits": [{"op": "clamp", "min": -1,)"
        R"( "max": null, "region": {"center": [0, 0, 1], "radius": 0.5}}]},)"
        R"( {"scale": 2, "region": {"vertices": [0, 1, 2]}, "edits":)"
        R"( [{"op": "scale", "which": "k2", "factor": 0.5}]}]})");
    cdsp::WriteFileAtomically(
        folder + "/spec_filters.json",
        R"({"scales": [{"edits": [{"op": "bilateral", "spatial_sigma": 1,)"
        R"( "filter_iterations": 2}, {"op": "cross_scale"},)"
        R"( {"op": "enhance", "lambda": 0.5}]}]})");
  } catch (const cdsp::Error& e) {
    std::fprintf(stderr, "cdsp_fuzz_seeds: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
