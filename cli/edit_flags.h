#ifndef CDSP_CLI_EDIT_FLAGS_H_
#define CDSP_CLI_EDIT_FLAGS_H_

// The edit table's parameters as command-line flags: one flag per
// parameter, with the table's name, default and help.

#include <string>

#include "cdsp/curvature/edit_table.h"

namespace cdsp::program {

/// Registers the flags, listed by --helpshort of the program whose main is
/// in `file` (pass __FILE__). Call once, during static initialization (its
/// result initializes a namespace-scope constant), so that the flags exist
/// when the command line is parsed.
bool RegisterEditFlags(const char* file);

/// "The edit: scale, set, …": the help of a program's --op flag.
const char* EditFlagHelp();

/// The edit `name` with the parameters given on the command line (those
/// left at their defaults are not part of the request) and --which.
EditRequest EditFromFlags(const std::string& name, const std::string& which);

/// The value of every parameter, given or default, by name.
double EditFlagValue(const std::string& name);

}  // namespace cdsp::program

#endif  // CDSP_CLI_EDIT_FLAGS_H_
