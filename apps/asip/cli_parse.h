// Parsing of list-valued command-line options shared by the subcommands.
#pragma once

#include <string>
#include <vector>

#include "sim/sim_options.h"

namespace asip::cli {

/// "1-5", "2,4" or "3" -> the listed scene configurations (1..5).
/// @throws std::invalid_argument naming `flag` for anything else.
std::vector<int> ParseConfigList(const std::string& text, const std::string& flag = "--configs");

/// The inverse of ParseConfigList: {1, 2, 3, 4, 5} -> "1-5", {2, 4} -> "2,4" (for the
/// defaults shown in --help, taken from the library's options).
std::string FormatConfigList(const std::vector<int>& configs);

/// "stop,clusters", "clusters" ... -> the execution modes, in order, each at most once.
/// @throws std::invalid_argument naming --execution for anything else.
std::vector<ExecutionMode> ParseExecutionList(const std::string& text);

}  // namespace asip::cli
