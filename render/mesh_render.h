#ifndef CDSP_RENDER_MESH_RENDER_H_
#define CDSP_RENDER_MESH_RENDER_H_

#include <array>
#include <cstdint>
#include <vector>

#include "cdsp/core/mesh.h"
#include "cdsp/render/image.h"

namespace cdsp {

/// How RenderMesh looks at a mesh. The camera looks at the centre of the
/// bounding box along −z (y up) after the mesh is turned by `azimuth` about
/// y and then by `elevation` about x; the projection is orthographic and
/// fits the bounding sphere into the image. With `frame_radius` > 0 the
/// camera frames the sphere (frame_center, frame_radius) instead, so that
/// renders of several shapes share one view (FrameOf gives the sphere that
/// holds them all).
struct RenderOptions {
  int width = 800;
  int height = 800;
  double azimuth_degrees = 0;
  double elevation_degrees = 0;
  std::array<double, 3> frame_center = {0, 0, 0};
  double frame_radius = 0;
  std::array<std::uint8_t, 3> background = {255, 255, 255};
};

/// Sets `options`' frame to the bounding sphere of the union of the meshes'
/// bounding boxes (the view in which each of them fits).
void FrameMeshes(const std::vector<const Mesh*>& meshes,
                 RenderOptions& options);

/// Renders `mesh` off screen (OpenGL through OSMesa) with one color per
/// vertex, shaded by a light at the camera (two-sided, so open surfaces
/// show both sides). Throws cdsp::Error when no OpenGL context can be made
/// and InvalidInputError for colors of the wrong count or a bad size.
RgbImage RenderMesh(const Mesh& mesh,
                    const std::vector<std::array<std::uint8_t, 3>>& colors,
                    const RenderOptions& options = {});

}  // namespace cdsp

#endif  // CDSP_RENDER_MESH_RENDER_H_
