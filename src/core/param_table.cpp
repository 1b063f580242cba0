#include "terranav/core/param_table.hpp"

#include <cmath>

namespace terranav {

bool inParamRange(double value, ParamRange range, const char** expected) {
  switch (range) {
    case ParamRange::kAny:
      *expected = "must be a finite number";
      return std::isfinite(value);
    case ParamRange::kPositive:
      *expected = "must be positive";
      return std::isfinite(value) && value > 0.0;
    case ParamRange::kNonNegative:
      *expected = "must be zero or positive";
      return std::isfinite(value) && value >= 0.0;
    case ParamRange::kNonPositive:
      *expected = "must be zero or negative";
      return std::isfinite(value) && value <= 0.0;
  }
  *expected = "is out of range";
  return false;
}

}  // namespace terranav
