#ifndef CDSP_CORE_FORMAT_H_
#define CDSP_CORE_FORMAT_H_

#include <string>

namespace cdsp {

/// `value` with at most `digits` significant digits, as printf's %g writes
/// it ("0.5", "1e+03", "nan", "inf"): numbers in messages, labels and SVG.
std::string FormatNumber(double value, int digits = 6);

/// Appends the shortest decimal text that reads back as exactly `value`:
/// numbers in files (meshes, CSV).
void AppendNumber(double value, std::string& out);
void AppendNumber(long long value, std::string& out);

}  // namespace cdsp

#endif  // CDSP_CORE_FORMAT_H_
