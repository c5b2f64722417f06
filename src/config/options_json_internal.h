// Helpers of the options readers (plan_options_json, sim_options_json): optional fields read
// within a range, sections, and the check that a config holds no key its reader does not know.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "formats/json_util.h"

namespace asip::io_internal {

/// An integer of up to 64 bits, exactly (JSON integers, or whole numbers below 2^53), within
/// [lo, hi]; throws JsonPathError otherwise.
int64_t ReadInt64(const nlohmann::ordered_json& v, const std::string& path, double lo, double hi);
uint64_t ReadUint64(const nlohmann::ordered_json& v, const std::string& path, double lo, double hi);

/// Reads j[key] into *out when present, within [lo, hi] (bools: true or false).
template <typename T>
void Read(const nlohmann::ordered_json& j, const std::string& path, const char* key, double lo,
          double hi, T* out) {
  if (!j.is_object() || !j.contains(key)) return;
  const std::string p = JoinPath(path, key);
  const nlohmann::ordered_json& v = j.at(key);
  if constexpr (std::is_same_v<T, bool>) {
    *out = ReadBool(v, p);
  } else if constexpr (std::is_integral_v<T> && sizeof(T) == 8 && std::is_signed_v<T>) {
    *out = ReadInt64(v, p, lo, hi);
  } else if constexpr (std::is_integral_v<T> && sizeof(T) == 8) {
    *out = ReadUint64(v, p, lo, hi);
  } else {
    const double x = std::is_integral_v<T> ? static_cast<double>(ReadInt(v, p)) : ReadNumber(v, p);
    if (x < lo || x > hi) throw JsonPathError(p, fmt::format("{} is outside [{}, {}]", x, lo, hi));
    *out = static_cast<T>(x);
  }
}

/// j[key] when present (it must be an object), else an empty object.
const nlohmann::ordered_json& Section(const nlohmann::ordered_json& j, const std::string& path,
                                      const char* key);

/// Reads j[key] into *out when present: a non-empty array of numbers, each within [lo, hi].
void ReadList(const nlohmann::ordered_json& j, const std::string& path, const char* key, double lo,
              double hi, std::vector<double>* out);

/// Throws JsonPathError "PATH.KEY: unknown key (did you mean 'K'? | expected one of: ...)" for
/// the first key of j, at any depth, that `reference` does not hold; objects of j are followed
/// where `reference` has an object (values of another type are left to the reader).
void RejectUnknownKeys(const nlohmann::ordered_json& j, const std::string& path,
                       const nlohmann::ordered_json& reference);

}  // namespace asip::io_internal
