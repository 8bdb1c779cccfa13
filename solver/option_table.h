#ifndef CDSP_SOLVER_OPTION_TABLE_H_
#define CDSP_SOLVER_OPTION_TABLE_H_

// The reconstruction's options by name: one table of each option's name,
// the values it accepts, its help and how it is read and written. The
// programs' flags, the JSON reports and readers, the Python keywords,
// Reconstruct's and ShapeEnergy's checks and the docs' table all read it,
// so an option is added here (and as a member of ShapeEnergyOptions or
// ReconstructionOptions).

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cdsp/solver/reconstruction.h"

namespace cdsp {

/// The type of an option's values.
enum class OptionKind {
  kNumber,  ///< a real number
  kWhole,   ///< a whole number
  kSwitch,  ///< true or false
  kChoice,  ///< one of `choices`, by name
};

/// An entry of the table.
struct OptionDefinition {
  std::string name;  ///< the flag, the JSON key and the Python keyword
  /// Earlier flag names the programs still accept.
  std::vector<std::string> aliases;
  OptionKind kind = OptionKind::kNumber;
  std::vector<std::string> choices;  ///< kChoice's names
  std::string accepted;              ///< the values it accepts, in words
  std::string help;
  /// A member of ShapeEnergyOptions (checked by ShapeEnergy too).
  bool energy = false;
  /// The option's value in `options`: a number, a whole number, a bool or
  /// the choice's name.
  std::function<nlohmann::json(const ReconstructionOptions&)> get;
  /// Sets it; `value` has the kind's JSON type (CheckedValue's result).
  std::function<void(ReconstructionOptions&, const nlohmann::json&)> set;
  /// Whether a value of the right type is one the option accepts.
  std::function<bool(const nlohmann::json&)> accepts;
};

/// Every option, in the order the docs list them: the energy's, then the
/// solver's.
const std::vector<OptionDefinition>& OptionDefinitions();

/// The entry called `name` (or one of its aliases), or null.
const OptionDefinition* FindOption(const std::string& name);

/// `value` if it has the option's type and is accepted; else throws
/// InvalidInputError naming `source` (a flag, a key) and saying what the
/// option accepts. Whole numbers are accepted for numbers.
nlohmann::json CheckedValue(const OptionDefinition& option,
                            const nlohmann::json& value,
                            const std::string& source);

/// Throws InvalidInputError naming the first option of `options` outside
/// what it accepts (Reconstruct calls it).
void CheckOptions(const ReconstructionOptions& options);
/// The same for the energy's options alone (ShapeEnergy calls it).
void CheckEnergyOptions(const ShapeEnergyOptions& options);

/// The table as Markdown (option, default, accepted values, what it does):
/// the docs' copy (docs/solver.md) must equal it.
std::string OptionTableMarkdown();

}  // namespace cdsp

#endif  // CDSP_SOLVER_OPTION_TABLE_H_
