// The option table: every option's default is accepted, each one is read
// and checked by name, ShapeEnergy and Reconstruct refuse what it refuses,
// and the docs show the table.
#include "cdsp/solver/option_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cdsp/core/errors.h"
#include "cdsp/core/procedural_shapes.h"
#include "cdsp/solver/report_json.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

// A value of the option's type that it refuses (NaN for every number, −1 for
// every whole number, a name that is no choice), or null for switches.
nlohmann::json Refused(const OptionDefinition& o) {
  switch (o.kind) {
    case OptionKind::kNumber:
      return std::nan("");
    case OptionKind::kWhole:
      return -1;
    case OptionKind::kChoice:
      return "no_such_choice";
    case OptionKind::kSwitch:
      break;
  }
  return nullptr;
}

TEST(OptionTable, NamesAreUniqueAndDefaultsAccepted) {
  std::set<std::string> names;
  const ReconstructionOptions defaults;
  for (const OptionDefinition& o : OptionDefinitions()) {
    EXPECT_TRUE(names.insert(o.name).second) << o.name;
    for (const std::string& alias : o.aliases)
      EXPECT_TRUE(names.insert(alias).second) << alias;
    EXPECT_EQ(FindOption(o.name), &o);
    EXPECT_FALSE(o.help.empty()) << o.name;
    EXPECT_NO_THROW(CheckedValue(o, o.get(defaults), o.name)) << o.name;
  }
  EXPECT_NO_THROW(CheckOptions(defaults));
  EXPECT_EQ(FindOption("no_such_option"), nullptr);
  EXPECT_EQ(FindOption("outer_iterations")->name, "max_outer_iterations");
}

// Every option but the switches refuses some value of its type, by its
// name, in the JSON reader, in Reconstruct's check and (for the energy's)
// in ShapeEnergy's; the message names the option and what it accepts.
TEST(OptionTable, EveryCheckRefusesByName) {
  const Mesh mesh = Icosphere(1, 1).mesh;
  const TargetField targets = MeshCurvatureTargets(mesh);
  for (const OptionDefinition& o : OptionDefinitions()) {
    const nlohmann::json bad = Refused(o);
    if (bad.is_null()) continue;
    SCOPED_TRACE(o.name);
    try {
      OptionsFromJson({{o.name, bad}});
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const InvalidInputError& e) {
      EXPECT_NE(std::string(e.what()).find("option " + o.name + " must be " +
                                           o.accepted),
                std::string::npos)
          << e.what();
    }
    if (o.kind == OptionKind::kChoice) continue;  // an enum holds no bad value
    ReconstructionOptions options;
    o.set(options, bad);
    EXPECT_THROW(CheckOptions(options), InvalidInputError);
    if (o.energy) {
      EXPECT_THROW(ShapeEnergy(mesh, {targets}, options), InvalidInputError);
    }
  }
}

TEST(OptionTable, JsonWritesEveryOptionInTheTablesOrder) {
  const nlohmann::ordered_json j = OptionsToJson(ReconstructionOptions{});
  ASSERT_EQ(j.size(), OptionDefinitions().size());
  std::size_t i = 0;
  for (const auto& [key, value] : j.items())
    EXPECT_EQ(key, OptionDefinitions()[i++].name);
  // An alias is a flag's earlier name, not a key.
  EXPECT_THROW(OptionsFromJson({{"outer_iterations", 3}}), InvalidInputError);
}

TEST(OptionTable, TheDocsShowTheTable) {
  EXPECT_EQ(testing::MarkedSection(CDSP_SOLVER_DOC, "option table"),
            OptionTableMarkdown())
      << "The table:\n"
      << OptionTableMarkdown() << "(end)";
}

}  // namespace
}  // namespace cdsp
