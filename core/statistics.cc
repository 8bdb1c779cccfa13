#include "cdsp/core/statistics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cdsp/core/errors.h"

namespace cdsp {

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) throw InvalidInputError("percentile of no values");
  if (!(p >= 0 && p <= 100))
    throw InvalidInputError("a percentile must be within [0, 100]");
  std::sort(values.begin(), values.end());
  const double position = p / 100 * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - below) * (values[above] - values[below]);
}

}  // namespace cdsp
