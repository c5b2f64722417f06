// Reading JSON files with errors that name the file and the JSON path, and writing output
// files atomically (temporary file + rename) so that no half-written file is ever left.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "geometry/types.h"

namespace asip {

/// Bad input: the message is one line, "FILE: PLACE: what is wrong".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Largest input file read, bytes.
constexpr size_t kMaxInputBytes = 64u << 20;

/// Reads a whole file; throws InputError for a missing file, a directory, an unreadable or
/// empty file, or one over kMaxInputBytes.
std::string ReadFileText(const std::string& path);

/// `s` fit for a one-line message: control characters escaped (\n, \t, \xNN) and at most
/// `max_chars` bytes kept (then "..."). For text from the input: keys, values, file names.
std::string Printable(std::string_view s, size_t max_chars = 60);

/// Parses JSON; a syntax error becomes "FILE: line L, column C: not valid JSON (...)".
nlohmann::ordered_json ParseJson(const std::string& text, const std::string& file);

/// Writes content to path through a temporary file in the same folder and a rename.
void WriteFileAtomic(const std::string& path, const std::string& content);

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
