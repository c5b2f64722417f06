// Reading JSON with errors that name the file and the JSON path, typed access to JSON values,
// and JSON written for people (short arrays on one line).
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/error.h"
#include "common/files.h"
#include "geometry/types.h"

namespace asip {

/// Parses JSON; a syntax error becomes "FILE: line L, column C: not valid JSON (...)".
nlohmann::ordered_json ParseJson(const std::string& text, const std::string& file);

/// Typed access with JSON-path errors; `path` is the JSON path of `v` (e.g. "walls[3]").
/// Errors are thrown as JsonPathError and turned into InputError by the file readers.
class JsonPathError : public std::runtime_error {
 public:
  JsonPathError(const std::string& path, const std::string& what)
      : std::runtime_error(path + ": " + what) {}
};

std::string JoinPath(const std::string& base, const std::string& key);
std::string IndexPath(const std::string& base, size_t i);
const nlohmann::ordered_json& RequireKey(const nlohmann::ordered_json& obj, const char* key,
                                         const std::string& path);
void RequireObject(const nlohmann::ordered_json& v, const std::string& path);
void RequireArray(const nlohmann::ordered_json& v, const std::string& path);
double ReadNumber(const nlohmann::ordered_json& v, const std::string& path);
int ReadInt(const nlohmann::ordered_json& v, const std::string& path);
bool ReadBool(const nlohmann::ordered_json& v, const std::string& path);
std::string ReadString(const nlohmann::ordered_json& v, const std::string& path);
Vec2 ReadVec2(const nlohmann::ordered_json& v, const std::string& path);
Vec3 ReadVec3(const nlohmann::ordered_json& v, const std::string& path);
/// Optional number: `fallback` when the key is absent.
double ReadNumberOr(const nlohmann::ordered_json& obj, const char* key, double fallback,
                    const std::string& path);

/// Indented JSON that keeps short numeric arrays (points) on one line; trailing newline.
std::string DumpPretty(const nlohmann::ordered_json& j);

nlohmann::ordered_json ToJson(const Vec2& v);
nlohmann::ordered_json ToJson(const Vec3& v);

}  // namespace asip
