// Internals shared by the TSP solver's source files: the cost view with the open-path dummy node,
// candidate lists, the random source and the two iterated local searches. Not a public API.
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "global/tsp.h"

namespace asip::tsp_internal {

/// The costs the local search sees: the instance, plus for an open path one dummy node (index n)
/// that closes the path. Symmetric: dummy-start costs 0, dummy-other costs `big`, so every tour
/// pays `big` once and the rest is the path. Asymmetric: dummy->start 0, dummy->other `big`,
/// x->dummy 0.
class CostView {
 public:
  CostView(const TspInstance& instance, bool open_path, int start);

  int size() const { return n_; }
  int real_size() const { return n_real_; }
  bool symmetric() const { return instance_->symmetric(); }
  bool has_dummy() const { return n_ != n_real_; }
  int start() const { return start_; }
  const TspInstance& instance() const { return *instance_; }
  /// Tolerance for "strictly shorter" [cost units].
  double eps() const { return eps_; }

  double operator()(int i, int j) const {
    if (i >= n_real_ || j >= n_real_) return DummyCost(i, j);
    return instance_->Cost(i, j);
  }

 private:
  double DummyCost(int i, int j) const;

  const TspInstance* instance_;
  int n_real_;
  int n_;
  int start_;
  double big_ = 0.0;
  double eps_ = 1e-9;
};

/// Candidate lists: out[i] holds nodes j with small cost(i, j), by increasing cost.
struct Candidates {
  std::vector<std::vector<int>> out;
};
Candidates BuildCandidates(const CostView& cost, const TspOptions& opts);

/// xorshift-style generator with a fixed, platform-independent sequence.
class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed * 0x9E3779B97F4A7C15ull + 0x2545F4914F6CDD1Dull) {}
  uint64_t Next() {
    s_ += 0x9E3779B97F4A7C15ull;
    uint64_t z = s_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform integer in [0, n).
  int Uniform(int n) { return static_cast<int>(Next() % static_cast<uint64_t>(n)); }

 private:
  uint64_t s_;
};

/// Stopping rules of one iterated local search.
struct SearchLimits {
  std::chrono::steady_clock::time_point deadline;
  bool has_deadline = false;
  int64_t max_iterations = -1;
  int64_t max_stall_iterations = -1;
  bool Expired() const { return has_deadline && std::chrono::steady_clock::now() >= deadline; }
  /// Why a search that has run `iterations` rounds, the last `stall` without improvement,
  /// must stop now; false when it may go on.
  bool ShouldStop(int64_t iterations, int64_t stall, TspStatus* why) const {
    if (max_iterations >= 0 && iterations >= max_iterations) {
      *why = TspStatus::kIterationLimit;
    } else if (max_stall_iterations >= 0 && stall >= max_stall_iterations) {
      *why = TspStatus::kStalled;
    } else if (Expired()) {
      *why = TspStatus::kTimeLimit;
    } else {
      return false;
    }
    return true;
  }
};

struct SearchStats {
  int64_t iterations = 0;
  TspStatus status = TspStatus::kIterationLimit;
  /// When the returned (best) tour was found.
  std::chrono::steady_clock::time_point best_at = std::chrono::steady_clock::now();
};

/// The iterated local search both move sets share: from a locally optimal tour of length
/// `len`, repeat kick + local search; keep a shorter tour (recorded in *best), keep an equal or
/// at most `threshold` longer one (threshold accepting, to drift along plateaus), else undo.
/// kick() perturbs and returns the length change, search() runs the local search and returns
/// its gain, undo() reverts both, order() is the current tour.
template <typename Kick, typename Search, typename UndoFn, typename Order>
SearchStats IterateKicks(double len, double threshold, double eps, const SearchLimits& limits,
                         std::vector<int>* best, Kick kick, Search search, UndoFn undo,
                         Order order) {
  SearchStats stats;
  double best_len = len;
  *best = order();
  int64_t stall = 0;
  while (!limits.ShouldStop(stats.iterations, stall, &stats.status)) {
    ++stats.iterations;
    const double delta = kick();
    const double new_len = len + delta - search();
    if (new_len < best_len - eps) {
      len = best_len = new_len;
      *best = order();
      stats.best_at = std::chrono::steady_clock::now();
      stall = 0;
    } else if (new_len <= len + eps + threshold) {
      len = new_len;
      ++stall;
    } else {
      undo();
      ++stall;
    }
  }
  return stats;
}

/// Improves the closed tour `order` (a permutation of 0..cost.size()-1) in place; symmetric costs.
SearchStats IteratedSymmetricSearch(const CostView& cost, const Candidates& cand,
                                    const TspOptions& opts, const SearchLimits& limits,
                                    std::vector<int>& order);

/// The same for asymmetric costs: moves that keep every segment's direction.
SearchStats IteratedAsymmetricSearch(const CostView& cost, const Candidates& cand,
                                     const TspOptions& opts, const SearchLimits& limits,
                                     std::vector<int>& order);

/// Cost of the closed tour `order` under `cost`.
double ClosedLength(const CostView& cost, const std::vector<int>& order);

}  // namespace asip::tsp_internal
