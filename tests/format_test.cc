#include "cdsp/core/format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cdsp/core/mesh_geometry.h"
#include "cdsp/core/procedural_shapes.h"

namespace cdsp {
namespace {

TEST(Format, NumbersAsPrintfWritesThem) {
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(1234567), "1.23457e+06");
  EXPECT_EQ(FormatNumber(3.14159, 3), "3.14");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
}

}  // namespace
}  // namespace cdsp
