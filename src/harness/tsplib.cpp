// TSPLIB95 reader: header keywords, NODE_COORD_SECTION (EUC_2D) and EDGE_WEIGHT_SECTION
// (FULL_MATRIX), with "FILE:LINE: what" errors; plus the table of best known lengths.
#include "harness/tsplib.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace asip {
namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Reads whitespace-separated numbers across lines, keeping track of the line for messages.
class TokenReader {
 public:
  TokenReader(const std::vector<std::string>& lines, size_t line, const std::string& source)
      : lines_(lines), line_(line), source_(source) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(source_ + ":" + std::to_string(std::min(line_, lines_.size()) + 1) +
                             ": " + what);
  }

  // Next number; `what` describes it for the error message.
  double Number(const std::string& what) {
    while (line_ < lines_.size()) {
      const std::string& s = lines_[line_];
      while (col_ < s.size() && std::isspace(static_cast<unsigned char>(s[col_]))) ++col_;
      if (col_ < s.size()) {
        size_t end = col_;
        while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
        const std::string tok = s.substr(col_, end - col_);
        col_ = end;
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
        if (ec != std::errc() || ptr != tok.data() + tok.size() || !std::isfinite(v)) {
          Fail("expected a number for " + what + ", got '" + tok + "'");
        }
        return v;
      }
      ++line_;
      col_ = 0;
    }
    --line_;
    Fail("file ends before " + what);
  }

  // Line index after the last token read (the rest of the current line is skipped).
  size_t NextLine() const { return col_ == 0 ? line_ : line_ + 1; }
  size_t line() const { return line_; }

 private:
  const std::vector<std::string>& lines_;
  size_t line_;
  size_t col_ = 0;
  const std::string& source_;
};

int ParseDimension(const std::string& value, TokenReader& at) {
  int n = 0;
  const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc() || ptr != value.data() + value.size() || n < 1) {
    at.Fail("DIMENSION must be a positive integer, got '" + value + "'");
  }
  return n;
}

// What the reader has found so far.
struct TsplibState {
  TsplibProblem prob;
  std::string format;  ///< EDGE_WEIGHT_FORMAT
  bool have_coords = false, have_weights = false;
};

// A header line `key: value`: stores NAME, TYPE, DIMENSION and the edge weight type and
// format, skips informative keywords, fails on anything else.
void ReadHeader(const std::string& key, const std::string& value, TokenReader& at,
                TsplibState* st) {
  TsplibProblem& prob = st->prob;
  if (key == "NAME") {
    prob.name = value;
  } else if (key == "TYPE") {
    if (value != "TSP" && value != "ATSP") {
      at.Fail("unsupported TYPE '" + value + "' (supported: TSP, ATSP)");
    }
    prob.type = value;
  } else if (key == "DIMENSION") {
    prob.dimension = ParseDimension(value, at);
  } else if (key == "EDGE_WEIGHT_TYPE") {
    if (value != "EUC_2D" && value != "EXPLICIT") {
      at.Fail("unsupported EDGE_WEIGHT_TYPE '" + value + "' (supported: EUC_2D, EXPLICIT)");
    }
    prob.edge_weight_type = value;
  } else if (key == "EDGE_WEIGHT_FORMAT") {
    if (value != "FULL_MATRIX") {
      at.Fail("unsupported EDGE_WEIGHT_FORMAT '" + value + "' (supported: FULL_MATRIX)");
    }
    st->format = value;
  } else if (key == "COMMENT" || key == "NODE_COORD_TYPE" || key == "DISPLAY_DATA_TYPE") {
    // informative only
  } else {
    at.Fail("unsupported TSPLIB keyword '" + key + "'");
  }
}

// NODE_COORD_SECTION: n lines "id x y", each id once.
void ReadNodeCoords(int n, TokenReader& tok, TsplibProblem* prob) {
  prob->coords.assign(n, Eigen::Vector2d::Zero());
  std::vector<char> seen(n, 0);
  for (int k = 0; k < n; ++k) {
    const double id = tok.Number("node id " + std::to_string(k + 1) + " of " + std::to_string(n));
    if (id != std::floor(id) || id < 1 || id > n || seen[static_cast<int>(id) - 1]) {
      tok.Fail("node id must be a new integer in 1.." + std::to_string(n));
    }
    const int v = static_cast<int>(id) - 1;
    seen[v] = 1;
    prob->coords[v].x() = tok.Number("x of node " + std::to_string(v + 1));
    prob->coords[v].y() = tok.Number("y of node " + std::to_string(v + 1));
  }
}

// EDGE_WEIGHT_SECTION in FULL_MATRIX format: n * n weights, row by row.
void ReadWeights(int n, TokenReader& tok, TsplibProblem* prob) {
  prob->weights.resize(static_cast<size_t>(n) * n);
  for (size_t k = 0; k < prob->weights.size(); ++k) {
    prob->weights[k] = tok.Number("weight " + std::to_string(k + 1) + " of " +
                                  std::to_string(prob->weights.size()));
  }
}

// Values per node in DISPLAY_DATA_SECTION: id, x, y.
constexpr int kDisplayValuesPerNode = 3;

// The data section `key` whose keyword is on line i; returns the line after its data.
size_t ReadSection(const std::string& key, const std::vector<std::string>& lines, size_t i,
                   const std::string& source, TokenReader& at, TsplibState* st) {
  TsplibProblem& prob = st->prob;
  if (prob.dimension < 1) at.Fail(key + " before DIMENSION");
  const int n = prob.dimension;
  TokenReader tok(lines, i + 1, source);
  if (key == "NODE_COORD_SECTION") {
    if (prob.edge_weight_type != "EUC_2D") {
      at.Fail("NODE_COORD_SECTION needs EDGE_WEIGHT_TYPE EUC_2D");
    }
    ReadNodeCoords(n, tok, &prob);
    st->have_coords = true;
  } else if (key == "EDGE_WEIGHT_SECTION") {
    if (prob.edge_weight_type != "EXPLICIT" || st->format != "FULL_MATRIX") {
      at.Fail("EDGE_WEIGHT_SECTION needs EDGE_WEIGHT_TYPE EXPLICIT and FULL_MATRIX format");
    }
    ReadWeights(n, tok, &prob);
    st->have_weights = true;
  } else {
    for (int k = 0; k < kDisplayValuesPerNode * n; ++k) tok.Number("display data");  // unused
  }
  return tok.NextLine();
}

// Fails, at the last line, when a required keyword or section is missing.
void CheckComplete(const TsplibState& st, const std::vector<std::string>& lines,
                   const std::string& source) {
  const TsplibProblem& prob = st.prob;
  TokenReader end(lines, lines.empty() ? 0 : lines.size() - 1, source);
  if (prob.type.empty()) end.Fail("missing TYPE");
  if (prob.dimension < 1) end.Fail("missing DIMENSION");
  if (prob.edge_weight_type.empty()) end.Fail("missing EDGE_WEIGHT_TYPE");
  if (prob.edge_weight_type == "EUC_2D" && !st.have_coords) end.Fail("missing NODE_COORD_SECTION");
  if (prob.edge_weight_type == "EXPLICIT" && !st.have_weights) {
    end.Fail("missing EDGE_WEIGHT_SECTION");
  }
}

}  // namespace

TsplibProblem ParseTsplib(std::istream& in, const std::string& source) {
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  TsplibState st;
  size_t i = 0;
  while (i < lines.size()) {
    const std::string line = Trim(lines[i]);
    TokenReader at(lines, i, source);
    if (line.empty()) {
      ++i;
      continue;
    }
    const auto colon = line.find(':');
    const std::string key = Trim(line.substr(0, colon));
    const std::string value = colon == std::string::npos ? "" : Trim(line.substr(colon + 1));
    if (key == "EOF") break;
    if (key == "NODE_COORD_SECTION" || key == "EDGE_WEIGHT_SECTION" ||
        key == "DISPLAY_DATA_SECTION") {
      i = ReadSection(key, lines, i, source, at, &st);
      continue;
    }
    ReadHeader(key, value, at, &st);
    ++i;
  }
  CheckComplete(st, lines, source);
  if (st.prob.name.empty()) st.prob.name = std::filesystem::path(source).stem().string();
  return st.prob;
}

TsplibProblem ReadTsplib(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return ParseTsplib(in, path);
}

TspInstance TsplibProblem::ToInstance() const {
  if (edge_weight_type == "EUC_2D") return TspInstance::FromPoints(coords, /*round_to_int=*/true);
  return TspInstance::FromMatrix(dimension, weights);
}

std::map<std::string, double> ParseTsplibOptima(std::istream& in, const std::string& source) {
  std::map<std::string, double> optima;
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    const std::string line = Trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    const auto colon = line.find(':');
    const std::string name = Trim(line.substr(0, colon));
    const std::string value = colon == std::string::npos ? "" : Trim(line.substr(colon + 1));
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (name.empty() || value.empty() || ec != std::errc() || ptr != value.data() + value.size() ||
        !std::isfinite(v) || v < 0) {
      throw std::runtime_error(source + ":" + std::to_string(line_no) +
                               ": expected 'name : length', got '" + line + "'");
    }
    optima[name] = v;
  }
  return optima;
}

std::map<std::string, double> ReadTsplibOptima(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ":0: cannot open file");
  return ParseTsplibOptima(in, path);
}

}  // namespace asip
