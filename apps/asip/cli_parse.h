// Parsing of list-valued command-line options shared by the subcommands.
#pragma once

#include <string>
#include <vector>

namespace asip::cli {

/// "1-5", "2,4" or "3" -> the listed scene configurations (1..5).
/// @throws std::invalid_argument naming `flag` for anything else.
std::vector<int> ParseConfigList(const std::string& text, const std::string& flag = "--configs");

}  // namespace asip::cli
