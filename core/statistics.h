#ifndef CDSP_CORE_STATISTICS_H_
#define CDSP_CORE_STATISTICS_H_

#include <vector>

namespace cdsp {

/// The p-th percentile (0–100) of `values`, linearly interpolated between
/// the sorted values. Throws InvalidInputError for an empty list or p
/// outside [0, 100].
double Percentile(std::vector<double> values, double p);

}  // namespace cdsp

#endif  // CDSP_CORE_STATISTICS_H_
