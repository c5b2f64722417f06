// Small file helpers the test programs share.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace asip::test {

/// The whole file as bytes; "" when it is missing or unreadable (tests compare it, or check
/// that an output was not left behind).
inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace asip::test
