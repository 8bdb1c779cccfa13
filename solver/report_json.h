#ifndef CDSP_SOLVER_REPORT_JSON_H_
#define CDSP_SOLVER_REPORT_JSON_H_

// The reconstruction's report and options as JSON: the one layout that
// cdsp_edit --report, cdsp_bench --json and cdsp_reproduce's summary write.

#include <nlohmann/json.hpp>

#include "cdsp/solver/reconstruction.h"

namespace cdsp {

/// Every field of `report`, under the field's own name, "sigma" first. A NaN
/// (a σ that is 0/0) is written out (dump) as null.
nlohmann::ordered_json ReportToJson(const ReconstructionReport& report);

/// Every option of `options` under its name in the option table
/// (option_table.h), choices by their names; the callbacks are left out.
nlohmann::ordered_json OptionsToJson(const ReconstructionOptions& options);

/// `options` with the values of `changes`, an object keyed as OptionsToJson
/// writes (any subset): how bindings and files set options by name. Throws
/// InvalidInputError naming the key for an unknown key, or a value of the
/// wrong type or outside what the option accepts (option_table.h).
ReconstructionOptions OptionsFromJson(const nlohmann::json& changes,
                                      ReconstructionOptions options = {});

}  // namespace cdsp

#endif  // CDSP_SOLVER_REPORT_JSON_H_
