#include "cdsp/core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/curvature/curvature_field.h"
#include "cdsp/render/curvature_plots.h"
#include "cdsp/render/image.h"
#include "cdsp/render/mesh_render.h"

namespace cdsp {
namespace {

TEST(Percentile, InterpolatesBetweenSortedValues) {
  EXPECT_EQ(Percentile({5, 1, 3}, 0), 1);
  EXPECT_EQ(Percentile({5, 1, 3}, 50), 3);
  EXPECT_EQ(Percentile({5, 1, 3}, 75), 4);
  EXPECT_EQ(Percentile({5, 1, 3}, 100), 5);
  EXPECT_THROW(Percentile({}, 50), InvalidInputError);
  EXPECT_THROW(Percentile({1}, 101), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
