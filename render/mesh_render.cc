#include "cdsp/render/mesh_render.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "cdsp/core/errors.h"
#include "cdsp/core/mesh_geometry.h"

namespace cdsp {
namespace {

// Owns an OSMesa context for one rendering.
class OffscreenContext {
 public:
  OffscreenContext(int width, int height)
      : buffer_(4 * static_cast<std::size_t>(width) * height) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr)
      throw Error("OSMesa: cannot create an OpenGL context");
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width,
                           height)) {
      OSMesaDestroyContext(context_);
      throw Error("OSMesa: cannot bind the image buffer");
    }
  }
  ~OffscreenContext() {
    // Unbind first: Mesa frees the framebuffer it made for the binding only
    // then.
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;
  const std::vector<std::uint8_t>& buffer() const { return buffer_; }

 private:
  std::vector<std::uint8_t> buffer_;
  OSMesaContext context_;
};

}  // namespace

void FrameMeshes(const std::vector<const Mesh*>& meshes,
                 RenderOptions& options) {
  Eigen::AlignedBox3d box;
  for (const Mesh* mesh : meshes)
    if (!mesh->faces.empty()) box.extend(UsedBoundingBox(*mesh));
  if (box.isEmpty()) return;
  options.frame_center = {box.center().x(), box.center().y(), box.center().z()};
  options.frame_radius = std::max(0.5 * box.diagonal().norm(), 1e-300);
}

namespace {

// The vertices in view coordinates: the frame (by default the mesh's
// bounding box) centred, turned, and its sphere scaled to radius 1.
std::vector<Eigen::Vector3d> ViewPoints(const Mesh& mesh,
                                        const RenderOptions& options) {
  RenderOptions frame = options;
  if (frame.frame_radius <= 0) {
    frame.frame_center = {0, 0, 0};
    frame.frame_radius = 1;
    FrameMeshes({&mesh}, frame);
  }
  const Eigen::Vector3d center(frame.frame_center[0], frame.frame_center[1],
                               frame.frame_center[2]);
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(options.elevation_degrees * kPi / 180,
                         Eigen::Vector3d::UnitX()) *
       Eigen::AngleAxisd(options.azimuth_degrees * kPi / 180,
                         Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  std::vector<Eigen::Vector3d> points(mesh.num_vertices());
  for (int v = 0; v < mesh.num_vertices(); ++v)
    points[v] = turn * (mesh.vertex(v) - center) / frame.frame_radius;
  return points;
}

// Gouraud-shaded triangles under a two-sided headlight (30% ambient, 70%
// diffuse), with area-weighted vertex normals, into the current context.
void DrawShaded(const Mesh& mesh, const std::vector<Eigen::Vector3d>& points,
                const std::vector<std::array<std::uint8_t, 3>>& colors,
                const RenderOptions& options) {
  std::vector<Eigen::Vector3d> normals(mesh.num_vertices(),
                                       Eigen::Vector3d::Zero());
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3d n =
        (points[f[1]] - points[f[0]]).cross(points[f[2]] - points[f[0]]);
    for (int v : f) normals[v] += n;
  }
  glViewport(0, 0, options.width, options.height);
  glClearColor(options.background[0] / 255.f, options.background[1] / 255.f,
               options.background[2] / 255.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double aspect = static_cast<double>(options.width) / options.height;
  const double half_x = aspect >= 1 ? 1.05 * aspect : 1.05;
  const double half_y = aspect >= 1 ? 1.05 : 1.05 / aspect;
  glOrtho(-half_x, half_x, -half_y, half_y, -2, 2);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLES);
  for (const auto& f : mesh.faces) {
    for (int v : f) {
      const double length = normals[v].norm();
      const double diffuse = length > 0 ? std::abs(normals[v].z()) / length : 1;
      const double shade = 0.3 + 0.7 * diffuse;
      glColor3d(colors[v][0] / 255.0 * shade, colors[v][1] / 255.0 * shade,
                colors[v][2] / 255.0 * shade);
      glVertex3d(points[v].x(), points[v].y(), points[v].z());
    }
  }
  glEnd();
  glFinish();
}

// The context's RGBA buffer as an RGB image, top row first (OSMesa's rows
// run bottom to top).
RgbImage ReadImage(const std::vector<std::uint8_t>& rgba, int width,
                   int height) {
  RgbImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(3 * static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* source =
        &rgba[4 * static_cast<std::size_t>(height - 1 - y) * width];
    std::uint8_t* target =
        &image.pixels[3 * static_cast<std::size_t>(y) * width];
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) target[3 * x + c] = source[4 * x + c];
  }
  return image;
}

}  // namespace

RgbImage RenderMesh(const Mesh& mesh,
                    const std::vector<std::array<std::uint8_t, 3>>& colors,
                    const RenderOptions& options) {
  if (static_cast<int>(colors.size()) != mesh.num_vertices()) {
    throw InvalidInputError("render: " + std::to_string(colors.size()) +
                            " colors for " +
                            std::to_string(mesh.num_vertices()) + " vertices");
  }
  if (options.width < 1 || options.height < 1 || options.width > 16384 ||
      options.height > 16384) {
    throw InvalidInputError(
        "render: the image size must be between 1 and 16384 pixels a side");
  }
  const std::vector<Eigen::Vector3d> points = ViewPoints(mesh, options);
  OffscreenContext context(options.width, options.height);
  DrawShaded(mesh, points, colors, options);
  return ReadImage(context.buffer(), options.width, options.height);
}

}  // namespace cdsp
