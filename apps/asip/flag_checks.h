// Checks of command-line options as one-line errors that name the flag: range checks of
// numbers ("--wall-height: -1 must be positive"; NaN and infinities fail every check), and the
// library's errors about an option given the flag's name.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <initializer_list>
#include <string>
#include <string_view>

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

/// Calls `check`, a library call that validates the value of `flag`, and puts the flag before
/// its error: "--method: unknown method 'rrt' (one of: ...)".
template <typename Check>
void CheckFlag(const char* flag, Check&& check) {
  try {
    check();
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: {}", flag, e.what()));
  }
}

/// Calls `f` and returns its result. An error that names one of the `options` first
/// ("scale: 0 is not in (0, 64]"), each set by the flag of the same name, is rethrown naming
/// the flag instead ("--scale: 0 is not in (0, 64]"); any other error passes unchanged.
template <typename F>
auto NameFlags(std::initializer_list<std::string_view> options, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::exception& e) {
    const std::string_view what = e.what();
    for (std::string_view option : options) {
      if (what.size() > option.size() + 1 && what.substr(0, option.size()) == option &&
          what.substr(option.size(), 2) == ": ") {
        throw InputError(fmt::format("--{}", what));
      }
    }
    throw;
  }
}

}  // namespace asip::cli
