#include "cdsp/core/format.h"

#include <cstdio>

namespace cdsp {

std::string FormatNumber(double value, int digits) {
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace cdsp
