#include "cdsp/render/mesh_render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/image.h"

namespace cdsp {
namespace {

TEST(Png, RoundTrip) {
  RgbImage image;
  image.width = 3;
  image.height = 2;
  image.pixels = {255, 0, 0, 0, 255, 0, 0, 0, 255, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::string png = EncodePng(image);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const RgbImage back = DecodePng(png);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.pixels, image.pixels);
  EXPECT_THROW(DecodePng("not a png"), Error);
}

TEST(RenderMesh, ShowsTheColoredMeshOnTheBackground) {
  const Mesh sphere = Icosphere(3, 1).mesh;
  const std::vector<std::array<std::uint8_t, 3>> red(sphere.num_vertices(),
                                                     {200, 0, 0});
  RenderOptions options;
  options.width = 64;
  options.height = 48;
  const RgbImage image = RenderMesh(sphere, red, options);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.height, 48);
  // The middle faces the light: full red. A corner is background white.
  const std::uint8_t* middle = image.pixel(32, 24);
  EXPECT_NEAR(middle[0], 200, 3);
  EXPECT_EQ(middle[1], 0);
  const std::uint8_t* corner = image.pixel(0, 0);
  EXPECT_EQ(corner[0], 255);
  EXPECT_EQ(corner[1], 255);
  // Rim pixels are darker than the middle (shading).
  int rim = 0;
  for (int x = 0; x < 32; ++x)
    if (image.pixel(x, 24)[1] == 0 && image.pixel(x, 24)[0] < 150) ++rim;
  EXPECT_GT(rim, 0);
  EXPECT_THROW(RenderMesh(sphere, {}, options), InvalidInputError);
}

TEST(RenderMesh, AFrameGivesSeveralMeshesOneView) {
  const Mesh small = Icosphere(3, 1).mesh, large = Icosphere(3, 2).mesh;
  const std::vector<std::array<std::uint8_t, 3>> red(small.num_vertices(),
                                                     {200, 0, 0});
  auto width_on_middle_row = [&](const Mesh& mesh,
                                 const RenderOptions& options) {
    const RgbImage image = RenderMesh(mesh, red, options);
    int covered = 0;
    for (int x = 0; x < image.width; ++x)
      covered += image.pixel(x, image.height / 2)[1] != 255;
    return covered;
  };
  RenderOptions own;
  own.width = own.height = 100;
  // Each fitted to itself, the two spheres look the same.
  EXPECT_EQ(width_on_middle_row(small, own), width_on_middle_row(large, own));
  RenderOptions shared = own;
  FrameMeshes({&small, &large}, shared);
  EXPECT_NEAR(shared.frame_radius, 2 * std::sqrt(3.0), 1e-9);
  const int small_width = width_on_middle_row(small, shared),
            large_width = width_on_middle_row(large, shared);
  EXPECT_NEAR(2.0 * small_width / large_width, 1, 0.05);
}

}  // namespace
}  // namespace cdsp
