// `asip bench tsp`: runs the TSP solver on every TSPLIB file of a folder and compares the lengths
// with the best known ones (optimal.txt); table and JSON output (SPEC section 7).
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace asip {

struct TspBenchOptions {
  /// Wall-clock budget per instance [s].
  double time_limit_s = 1.0;
  /// Perturbation rounds per instance; < 0 means limited by time only.
  int64_t max_iterations = -1;
  /// Seed of the solver's random kicks.
  uint64_t seed = 1;
  /// Only files whose name (without extension) is listed here; empty means all.
  std::vector<std::string> only;
};

struct TspBenchRow {
  std::string name;  ///< problem name (file stem)
  int n = 0;         ///< nodes
  std::string kind;  ///< "tsp" or "atsp"
  double length = 0.0;
  double best = 0.0;            ///< best known length; NaN if optimal.txt does not list it
  double gap_pct = 0.0;         ///< 100 * (length - best) / best; NaN without best
  double time_s = 0.0;          ///< solve time [s], reading excluded
  double time_to_best_s = 0.0;  ///< until the returned tour was found [s]
  int64_t iterations = 0;
  std::string status;
};

struct TspBenchReport {
  TspBenchOptions options;
  std::string dir;
  std::vector<TspBenchRow> rows;
  double mean_gap_pct_tsp = 0.0;  ///< over rows of kind "tsp" with a best known length; NaN if none
  double mean_gap_pct_atsp = 0.0;  ///< the same for "atsp"
  double total_time_s = 0.0;
};

/// The *.tsp and *.atsp files of `dir` that RunTspBench solves, sorted by name (opts.only
/// applied). @throws std::runtime_error "DIR: not a folder".
std::vector<std::string> ListTspBenchFiles(const std::string& dir,
                                           const TspBenchOptions& opts = {});

/// Called after each instance with (instances done, instances in all, its row).
using TspBenchProgress = std::function<void(size_t, size_t, const TspBenchRow&)>;

/// Solves every *.tsp and *.atsp file in `dir` (sorted by name) with `opts`; `dir`/optimal.txt
/// gives the best known lengths (optional). Calls `progress` (if set) after each instance.
/// @throws std::runtime_error "PATH[:LINE]: ..." for a missing folder or a bad file.
TspBenchReport RunTspBench(const std::string& dir, const TspBenchOptions& opts = {},
                           const TspBenchProgress& progress = {});

/// Per instance: name, n, kind, length, best, gap %, seconds; then the mean gaps.
void PrintTspBenchTable(const TspBenchReport& report, std::ostream& out);

/// SPEC section 7 keys, plus "settings" and "machine" (hostname, nproc).
nlohmann::json TspBenchToJson(const TspBenchReport& report);

}  // namespace asip
