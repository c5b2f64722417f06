// JSON parsing with errors at the file position and JSON path, typed access (see json_util.h).
#include "formats/json_util.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace asip {

namespace {

// Line and column (from 1) of a byte offset.
std::pair<size_t, size_t> LineColumn(const std::string& text, size_t at) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// A SAX handler that only tracks the JSON path of the value being read, so that an error
// found by the parser (NaN, 1e400) can be reported at its path. Run after a failed parse.
class PathTracker : public nlohmann::json::json_sax_t {
 public:
  bool null() override { return Value(false); }
  bool boolean(bool) override { return Value(false); }
  bool number_integer(number_integer_t) override { return Value(true); }
  bool number_unsigned(number_unsigned_t) override { return Value(true); }
  bool number_float(number_float_t, const string_t&) override { return Value(true); }
  bool string(string_t&) override { return Value(false); }
  bool binary(binary_t&) override { return Value(false); }
  bool start_object(std::size_t) override {
    Value(false);
    frames_.push_back({false, 0, "", true});
    return true;
  }
  bool key(string_t& k) override {
    frames_.back().key = Printable(k);
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    Value(false);
    frames_.push_back({true, 0, "", true});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::json::exception&) override {
    error_at_ = position;
    // Name the innermost array of numbers (a point) rather than one of its coordinates.
    size_t depth = frames_.size();
    if (depth > 0 && frames_.back().is_array && frames_.back().all_numbers) {
      path_ = PathOf(depth - 1, false);
    } else {
      path_ = PathOf(depth, true);
    }
    return false;
  }
  const std::string& path() const { return path_; }
  size_t error_at() const { return error_at_; }

 private:
  struct Frame {
    bool is_array;
    size_t count;  // elements begun so far (arrays)
    std::string key;
    bool all_numbers;
  };
  bool Value(bool is_number) {
    if (!frames_.empty() && frames_.back().is_array) {
      ++frames_.back().count;
      frames_.back().all_numbers = frames_.back().all_numbers && is_number;
    }
    return true;
  }
  // Path of the first `depth` frames; `pending` adds the element now being read.
  std::string PathOf(size_t depth, bool pending) const {
    std::string p;
    for (size_t i = 0; i < depth; ++i) {
      const Frame& f = frames_[i];
      const bool last = i + 1 == depth;
      if (f.is_array) {
        // Enclosing arrays hold the current element at count - 1; the innermost one, when
        // its next element is the culprit, at count.
        const size_t idx = (last && pending) ? f.count : f.count - 1;
        p += fmt::format("[{}]", idx);
      } else if (!f.key.empty() || !last) {  // an object whose first key is not read yet
        p += (p.empty() ? "" : ".") + f.key;
      }
    }
    return p.empty() ? "(top level)" : p;
  }
  std::vector<Frame> frames_;
  std::string path_;
  size_t error_at_ = 0;
};

[[noreturn]] nlohmann::ordered_json ThrowSyntax(const std::string& file, size_t line, size_t col,
                                                const std::string& path, const std::string& why) {
  throw InputError(fmt::format("{}: line {}, column {}: not valid JSON{}{}", file, line, col,
                               why.empty() ? "" : " (" + why + ")",
                               path == "(top level)" ? "" : " in " + path));
}

}  // namespace

nlohmann::ordered_json ParseJson(const std::string& text, const std::string& file) {
  try {
    return nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::json::exception&) {
    // Parse again, tracking the JSON path, to say where the problem is.
  }
  PathTracker tracker;
  nlohmann::json::sax_parse(text, &tracker);
  const size_t at = std::min(tracker.error_at() > 0 ? tracker.error_at() - 1 : 0, text.size());
  const auto [line, col] = LineColumn(text, at);
  // A bad literal such as NaN or Infinity (which JSON lacks), or a number beyond a double.
  size_t tok = at;
  while (tok > 0 && (std::isalnum(static_cast<unsigned char>(text[tok - 1])) ||
                     text[tok - 1] == '.' || text[tok - 1] == '+' || text[tok - 1] == '-')) {
    --tok;
  }
  size_t tok_end = at;
  while (tok_end < text.size() &&
         (std::isalnum(static_cast<unsigned char>(text[tok_end])) || text[tok_end] == '.' ||
          text[tok_end] == '+' || text[tok_end] == '-')) {
    ++tok_end;
  }
  const std::string word = text.substr(tok, tok_end - tok);
  const auto [tline, tcol] = LineColumn(text, tok);
  std::string lower = word;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos) {
    throw InputError(
        fmt::format("{}: {}: not a finite number ({} is not JSON; line {}, "
                    "column {})",
                    file, tracker.path(), word, tline, tcol));
  }
  if (!word.empty() && (std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-') &&
      std::isinf(std::strtod(word.c_str(), nullptr))) {
    throw InputError(
        fmt::format("{}: {}: not a finite number ({} overflows; line {}, "
                    "column {})",
                    file, tracker.path(), word, tline, tcol));
  }
  if (at >= text.size() || text.find_first_not_of(" \t\r\n", at) == std::string::npos) {
    return ThrowSyntax(file, line, col, "(top level)", "file ends early");
  }
  // A bad word (e.g. `nul`, `True`) is reported where it starts.
  if (!word.empty() && std::isalpha(static_cast<unsigned char>(word[0]))) {
    return ThrowSyntax(file, tline, tcol, tracker.path(), "");
  }
  return ThrowSyntax(file, line, col, tracker.path(), "");
}

std::string JoinPath(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}
std::string IndexPath(const std::string& base, size_t i) { return fmt::format("{}[{}]", base, i); }

namespace {
const char* TypeName(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}
}  // namespace

const nlohmann::ordered_json& RequireKey(const nlohmann::ordered_json& obj, const char* key,
                                         const std::string& path) {
  RequireObject(obj, path.empty() ? "(top level)" : path);
  auto it = obj.find(key);
  if (it == obj.end()) throw JsonPathError(JoinPath(path, key), "missing required key");
  return *it;
}

void RequireObject(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_object())
    throw JsonPathError(path, fmt::format("expected an object, got {}", TypeName(v)));
}

void RequireArray(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_array())
    throw JsonPathError(path, fmt::format("expected an array, got {}", TypeName(v)));
}

double ReadNumber(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_number())
    throw JsonPathError(path, fmt::format("expected a number, got {}", TypeName(v)));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw JsonPathError(path, "not a finite number");
  return x;
}

int ReadInt(const nlohmann::ordered_json& v, const std::string& path) {
  const double x = ReadNumber(v, path);
  if (x != std::floor(x) || std::abs(x) > 2e9) throw JsonPathError(path, "expected an integer");
  return static_cast<int>(x);
}

bool ReadBool(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_boolean())
    throw JsonPathError(path, fmt::format("expected true or false, got {}", TypeName(v)));
  return v.get<bool>();
}

std::string ReadString(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_string())
    throw JsonPathError(path, fmt::format("expected a string, got {}", TypeName(v)));
  return v.get<std::string>();
}

Vec2 ReadVec2(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2) throw JsonPathError(path, "expected [x, y]");
  return {ReadNumber(v[0], path), ReadNumber(v[1], path)};
}

Vec3 ReadVec3(const nlohmann::ordered_json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 3) throw JsonPathError(path, "expected [x, y, z]");
  return {ReadNumber(v[0], path), ReadNumber(v[1], path), ReadNumber(v[2], path)};
}

double ReadNumberOr(const nlohmann::ordered_json& obj, const char* key, double fallback,
                    const std::string& path) {
  auto it = obj.find(key);
  return it == obj.end() ? fallback : ReadNumber(*it, JoinPath(path, key));
}

namespace {
bool IsScalar(const nlohmann::ordered_json& v) { return !v.is_array() && !v.is_object(); }
bool IsFlatArray(const nlohmann::ordered_json& v) {
  if (!v.is_array()) return false;
  for (const auto& e : v) {
    if (!IsScalar(e)) return false;
  }
  return true;
}
void Dump(const nlohmann::ordered_json& j, int indent, std::string* out) {
  const std::string pad(indent, ' '), pad2(indent + 2, ' ');
  if (IsScalar(j)) {
    *out += j.dump();
  } else if (IsFlatArray(j)) {
    *out += j.dump();
  } else if (j.is_array()) {
    // Arrays of points: inline when short, else one element per line.
    bool points = !j.empty();
    for (const auto& e : j) points = points && IsFlatArray(e) && e.size() <= 3;
    const std::string flat = j.dump();
    if (points && flat.size() <= 96) {
      *out += flat;
      return;
    }
    *out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      *out += pad2;
      Dump(j[i], indent + 2, out);
      *out += i + 1 < j.size() ? ",\n" : "\n";
    }
    *out += pad + "]";
  } else {
    if (j.empty()) {
      *out += "{}";
      return;
    }
    *out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      *out += pad2 + nlohmann::ordered_json(it.key()).dump() + ": ";
      Dump(it.value(), indent + 2, out);
      *out += i + 1 < j.size() ? ",\n" : "\n";
    }
    *out += pad + "}";
  }
}
}  // namespace

std::string DumpPretty(const nlohmann::ordered_json& j) {
  std::string out;
  Dump(j, 0, &out);
  return out + "\n";
}

nlohmann::ordered_json ToJson(const Vec2& v) { return {v.x(), v.y()}; }
nlohmann::ordered_json ToJson(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace asip
