#pragma once
// Ranges of numeric options, shared by the option descriptions (param_table.hpp).

namespace terranav {

/// Allowed range of a numeric option.
enum class ParamRange { kAny, kPositive, kNonNegative, kNonPositive };

/// True when `value` is finite and inside `range`; `expected` receives the wording for errors.
bool inParamRange(double value, ParamRange range, const char** expected);

}  // namespace terranav
