// Range checks of numeric command-line options, as one-line errors that name the flag
// ("--wall-height: -1 must be positive"); NaN and infinities fail every check.
#pragma once

#include <fmt/format.h>

#include <cmath>

#include "formats/json_util.h"

namespace asip::cli {

/// Throws InputError unless 0 < x < infinity.
inline void RequirePositive(const char* flag, double x) {
  if (!(x > 0) || !std::isfinite(x))
    throw InputError(fmt::format("{}: {} must be positive", flag, x));
}

/// Throws InputError unless 0 <= x < infinity.
inline void RequireNonNegative(const char* flag, double x) {
  if (!(x >= 0) || !std::isfinite(x)) {
    throw InputError(fmt::format("{}: {} must not be negative", flag, x));
  }
}

}  // namespace asip::cli
