#include "cdsp/core/enum_names.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "cdsp/curvature/curvature_edits.h"
#include "cdsp/curvature/curvature_tensor.h"
#include "cdsp/solver/reconstruction.h"

namespace cdsp {
namespace {

// Every name parses back to its value, and no two values share a name.
template <typename Enum>
void ExpectRoundTrip() {
  std::set<std::string> names;
  for (const auto& [value, name] : EnumNames<Enum>::kTable) {
    EXPECT_EQ(ParseName<Enum>(name, "x"), value) << name;
    EXPECT_STREQ(NameOf(value), name);
    EXPECT_TRUE(names.insert(name).second) << name;
  }
}

TEST(EnumNames, EveryTableRoundTrips) {
  ExpectRoundTrip<Which>();
  ExpectRoundTrip<PrincipalRule>();
  ExpectRoundTrip<MetricTerm>();
  ExpectRoundTrip<JacobianMode>();
  ExpectRoundTrip<FillOrdering>();
  ExpectRoundTrip<StepStrategy>();
}

TEST(EnumNames, AnUnknownNameListsTheChoices) {
  try {
    ParseName<PrincipalRule>("closest", "--principal_rule");
    FAIL() << "no error";
  } catch (const InvalidInputError& error) {
    EXPECT_STREQ(error.what(),
                 "--principal_rule must be tangent_plane, normal_eigenvector "
                 "or smallest_eigenvalue, not 'closest'");
  }
  EXPECT_EQ(NameChoices<MetricTerm>(), "conformal or isometric");
  EXPECT_EQ(NameChoices<Which>(), "k1, k2 or both");
  EXPECT_THROW(ParseName<Which>("K1", "--which"), InvalidInputError);
}

}  // namespace
}  // namespace cdsp
