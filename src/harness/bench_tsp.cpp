// TSPLIB benchmark of the TSP solver: one solve per file with the per-instance time limit, the gap
// to the best known length, a printed table and the JSON report of SPEC section 7.
#include "harness/bench_tsp.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <thread>

#include "global/tsp.h"
#include "harness/tsplib.h"

namespace asip {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double MeanGap(const std::vector<TspBenchRow>& rows, const std::string& kind) {
  double sum = 0.0;
  int count = 0;
  for (const auto& r : rows) {
    if (r.kind == kind && std::isfinite(r.gap_pct)) {
      sum += r.gap_pct;
      ++count;
    }
  }
  return count > 0 ? sum / count : kNaN;
}

nlohmann::json NumberOrNull(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string Hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

}  // namespace

std::vector<std::string> ListTspBenchFiles(const std::string& dir, const TspBenchOptions& opts) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a folder");
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || (ext != ".tsp" && ext != ".atsp")) continue;
    const std::string stem = entry.path().stem().string();
    if (!opts.only.empty() &&
        std::find(opts.only.begin(), opts.only.end(), stem) == opts.only.end()) {
      continue;
    }
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename().string() < b.filename().string();
  });
  std::vector<std::string> out;
  for (const fs::path& f : files) out.push_back(f.string());
  return out;
}

TspBenchReport RunTspBench(const std::string& dir, const TspBenchOptions& opts,
                           const TspBenchProgress& progress) {
  std::vector<fs::path> files;
  for (const std::string& f : ListTspBenchFiles(dir, opts)) files.emplace_back(f);
  const fs::path optimal = fs::path(dir) / "optimal.txt";
  const std::map<std::string, double> best =
      fs::exists(optimal) ? ReadTsplibOptima(optimal.string()) : std::map<std::string, double>{};

  TspBenchReport report;
  report.options = opts;
  report.dir = dir;
  for (const auto& file : files) {
    const TsplibProblem prob = ReadTsplib(file.string());
    const TspInstance instance = prob.ToInstance();
    TspOptions sopts;
    sopts.time_limit_s = opts.time_limit_s;
    sopts.max_iterations = opts.max_iterations;
    sopts.seed = opts.seed;
    const TspResult res = SolveTsp(instance, sopts);

    TspBenchRow row;
    row.name = file.stem().string();
    row.n = instance.size();
    row.kind = file.extension() == ".atsp" ? "atsp" : "tsp";
    row.length = res.length;
    const auto it = best.find(row.name);
    row.best = it == best.end() ? kNaN : it->second;
    row.gap_pct = it == best.end() || it->second <= 0.0
                      ? kNaN
                      : 100.0 * (res.length - it->second) / it->second;
    row.time_s = res.time_s;
    row.time_to_best_s = res.time_to_best_s;
    row.iterations = res.iterations;
    row.status = ToString(res.status);
    report.total_time_s += res.time_s;
    report.rows.push_back(row);
    if (progress) progress(report.rows.size(), files.size(), report.rows.back());
  }
  report.mean_gap_pct_tsp = MeanGap(report.rows, "tsp");
  report.mean_gap_pct_atsp = MeanGap(report.rows, "atsp");
  return report;
}

void PrintTspBenchTable(const TspBenchReport& report, std::ostream& out) {
  char line[200];
  std::snprintf(line, sizeof(line), "%-10s %6s %5s %12s %12s %8s %8s %9s\n", "instance", "n",
                "kind", "length", "best", "gap %", "time s", "found at");
  out << line;
  for (const auto& r : report.rows) {
    std::snprintf(line, sizeof(line), "%-10s %6d %5s %12.0f %12.0f %8.3f %8.3f %9.3f\n",
                  r.name.c_str(), r.n, r.kind.c_str(), r.length, r.best, r.gap_pct, r.time_s,
                  r.time_to_best_s);
    out << line;
  }
  std::snprintf(line, sizeof(line), "mean gap: tsp %.3f %%, atsp %.3f %% (time limit %.2f s)\n",
                report.mean_gap_pct_tsp, report.mean_gap_pct_atsp, report.options.time_limit_s);
  out << line;
}

nlohmann::json TspBenchToJson(const TspBenchReport& report) {
  nlohmann::json j;
  j["instances"] = nlohmann::json::array();
  for (const auto& r : report.rows) {
    j["instances"].push_back({{"name", r.name},
                              {"n", r.n},
                              {"kind", r.kind},
                              {"length", r.length},
                              {"best", NumberOrNull(r.best)},
                              {"gap_pct", NumberOrNull(r.gap_pct)},
                              {"time_s", r.time_s},
                              {"time_to_best_s", r.time_to_best_s},
                              {"iterations", r.iterations},
                              {"status", r.status}});
  }
  j["mean_gap_pct_tsp"] = NumberOrNull(report.mean_gap_pct_tsp);
  j["mean_gap_pct_atsp"] = NumberOrNull(report.mean_gap_pct_atsp);
  j["total_time_s"] = report.total_time_s;
  j["settings"] = {{"dir", report.dir},
                   {"time_limit_s", report.options.time_limit_s},
                   {"max_iterations", report.options.max_iterations},
                   {"seed", report.options.seed}};
  const TspOptions solver;  // the bench runs the solver's defaults apart from the above
  j["settings"]["solver"] = {{"neighbours", solver.neighbours},
                             {"asymmetric_neighbours", solver.asymmetric_neighbours},
                             {"quadrant_neighbours", solver.quadrant_neighbours},
                             {"max_chain_depth", solver.max_chain_depth},
                             {"or_opt_max_segment", solver.or_opt_max_segment},
                             {"kick_max_segment", solver.kick_max_segment},
                             {"accept_worse", solver.accept_worse}};
  j["machine"] = {{"hostname", Hostname()},
                  {"nproc", static_cast<int>(std::thread::hardware_concurrency())}};
  return j;
}

}  // namespace asip
