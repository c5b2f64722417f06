// List-valued option parsing (see cli_parse.h).
#include "cli_parse.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace asip::cli {

std::vector<int> ParseConfigList(const std::string& text, const std::string& flag) {
  std::vector<int> out;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    const std::string part = text.substr(at, comma - at);
    const size_t dash = part.find('-');
    try {
      size_t used = 0;
      const std::string lo_text = part.substr(0, dash);
      const int lo = std::stoi(lo_text, &used);
      if (used != lo_text.size()) throw std::invalid_argument("trailing");
      int hi = lo;
      if (dash != std::string::npos) {
        const std::string hi_text = part.substr(dash + 1);
        hi = std::stoi(hi_text, &used);
        if (used != hi_text.size()) throw std::invalid_argument("trailing");
      }
      if (lo < 1 || hi > 5 || lo > hi) throw std::out_of_range("range");
      for (int c = lo; c <= hi; ++c) out.push_back(c);
    } catch (const std::exception&) {
      throw std::invalid_argument(fmt::format(
          "{}: '{}' is not a list of configurations 1-5 (e.g. 1-5 or 2,4)", flag, text));
    }
    at = comma + 1;
  }
  return out;
}

std::vector<ExecutionMode> ParseExecutionList(const std::string& text) {
  std::vector<ExecutionMode> out;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    try {
      const ExecutionMode mode = ParseExecutionMode(text.substr(at, comma - at));
      if (std::find(out.begin(), out.end(), mode) != out.end()) {
        throw std::invalid_argument("repeated");
      }
      out.push_back(mode);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(fmt::format(
          "--execution: '{}' is not a list of distinct modes stop, clusters (e.g. stop,clusters)",
          text));
    }
    at = comma + 1;
  }
  return out;
}

std::string FormatConfigList(const std::vector<int>& configs) {
  std::string out;
  for (size_t i = 0; i < configs.size();) {
    size_t j = i;  // configs[i..j] count up by one
    while (j + 1 < configs.size() && configs[j + 1] == configs[j] + 1) ++j;
    if (!out.empty()) out += ",";
    out += j > i ? fmt::format("{}-{}", configs[i], configs[j]) : fmt::format("{}", configs[i]);
    i = j + 1;
  }
  return out;
}

}  // namespace asip::cli
