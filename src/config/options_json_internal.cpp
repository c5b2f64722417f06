// Helpers of the options readers (see options_json_internal.h).
#include "config/options_json_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace asip::io_internal {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kExactDouble = 9007199254740992.0;  // 2^53: doubles beyond are not exact

[[noreturn]] void Outside(const std::string& path, const std::string& value, double lo, double hi) {
  throw JsonPathError(path, fmt::format("{} is outside [{}, {}]", value, lo, hi));
}

// A whole double that is exact, else "expected an integer".
double WholeDouble(const Json& v, const std::string& path) {
  const double x = ReadNumber(v, path);
  if (x != std::floor(x) || std::abs(x) > kExactDouble) {
    throw JsonPathError(path, "expected an integer");
  }
  return x;
}

// Edit distance (insertions, deletions, substitutions) of two short keys.
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string UnknownKeyMessage(const std::string& key, const Json& reference) {
  std::string best, all;
  size_t best_distance = std::numeric_limits<size_t>::max();
  for (const auto& [name, value] : reference.items()) {
    all += (all.empty() ? "" : ", ") + name;
    const size_t d = EditDistance(key, name);
    if (d < best_distance) best_distance = d, best = name;
  }
  if (!best.empty() &&
      best_distance <= std::max<size_t>(1, std::min(key.size(), best.size()) / 3)) {
    return fmt::format("unknown key (did you mean '{}'?)", best);
  }
  return fmt::format("unknown key (expected one of: {})", all);
}

}  // namespace

int64_t ReadInt64(const Json& v, const std::string& path, double lo, double hi) {
  int64_t n = 0;
  if (v.is_number_unsigned()) {
    const uint64_t u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      Outside(path, std::to_string(u), lo, hi);
    }
    n = static_cast<int64_t>(u);
  } else if (v.is_number_integer()) {
    n = v.get<int64_t>();
  } else {
    n = static_cast<int64_t>(WholeDouble(v, path));
  }
  if (static_cast<double>(n) < lo || static_cast<double>(n) > hi) {
    Outside(path, std::to_string(n), lo, hi);
  }
  return n;
}

uint64_t ReadUint64(const Json& v, const std::string& path, double lo, double hi) {
  uint64_t u = 0;
  if (v.is_number_unsigned()) {
    u = v.get<uint64_t>();
  } else if (v.is_number_integer()) {    // signed: parsed text is unsigned when not negative,
    const int64_t n = v.get<int64_t>();  // but JSON built in code need not be
    if (n < 0) Outside(path, std::to_string(n), lo, hi);
    u = static_cast<uint64_t>(n);
  } else {
    const double x = WholeDouble(v, path);
    if (x < 0) Outside(path, fmt::format("{}", x), lo, hi);
    u = static_cast<uint64_t>(x);
  }
  if (static_cast<double>(u) < lo || static_cast<double>(u) > hi) {
    Outside(path, std::to_string(u), lo, hi);
  }
  return u;
}

const Json& Section(const Json& j, const std::string& path, const char* key) {
  static const Json kEmpty = Json::object();
  if (!j.is_object() || !j.contains(key)) return kEmpty;
  RequireObject(j.at(key), JoinPath(path, key));
  return j.at(key);
}

void ReadList(const Json& j, const std::string& path, const char* key, double lo, double hi,
              std::vector<double>* out) {
  if (!j.is_object() || !j.contains(key)) return;
  const std::string p = JoinPath(path, key);
  RequireArray(j.at(key), p);
  if (j.at(key).empty()) throw JsonPathError(p, "must not be empty");
  std::vector<double> v;
  for (size_t i = 0; i < j.at(key).size(); ++i) {
    const double x = ReadNumber(j.at(key)[i], IndexPath(p, i));
    if (x < lo || x > hi) {
      throw JsonPathError(IndexPath(p, i), fmt::format("{} is outside [{}, {}]", x, lo, hi));
    }
    v.push_back(x);
  }
  *out = std::move(v);
}

void RejectUnknownKeys(const Json& j, const std::string& path, const Json& reference) {
  if (!j.is_object() || !reference.is_object()) return;
  for (const auto& [key, value] : j.items()) {
    const auto it = reference.find(key);
    if (it == reference.end()) {
      throw JsonPathError(JoinPath(path, Printable(key)), UnknownKeyMessage(key, reference));
    }
    if (it->is_object()) RejectUnknownKeys(value, JoinPath(path, key), *it);
  }
}

}  // namespace asip::io_internal
