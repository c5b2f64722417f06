// TSP solver front end: instances, option checks, the initial tour, exhaustive search for tiny
// instances, and the hand-over to the symmetric or asymmetric iterated local search.
#include "global/tsp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "global/tsp_internal.h"

namespace asip {
namespace {

using tsp_internal::Candidates;
using tsp_internal::CostView;

// Instances up to this size are enumerated (at most 6! orders).
constexpr int kMaxExhaustive = 7;

void CheckOptions(const TspInstance& instance, const TspOptions& opts) {
  const int n = instance.size();
  if (opts.start_node < 0 || opts.start_node >= n) {
    throw std::invalid_argument("TspOptions.start_node " + std::to_string(opts.start_node) +
                                " is outside 0.." + std::to_string(n - 1));
  }
  if (opts.neighbours < 1 || opts.asymmetric_neighbours < 1) {
    throw std::invalid_argument("TspOptions.neighbours and asymmetric_neighbours must be >= 1");
  }
  if (!(opts.accept_worse >= 0.0))
    throw std::invalid_argument("TspOptions.accept_worse must be >= 0");
  if (opts.quadrant_neighbours < 0) {
    throw std::invalid_argument("TspOptions.quadrant_neighbours must be >= 0");
  }
  if (opts.max_chain_depth < 1)
    throw std::invalid_argument("TspOptions.max_chain_depth must be >= 1");
  if (opts.or_opt_max_segment < 0) {
    throw std::invalid_argument("TspOptions.or_opt_max_segment must be >= 0");
  }
  if (opts.kick_max_segment < 1) {
    throw std::invalid_argument("TspOptions.kick_max_segment must be >= 1");
  }
  if (!std::isfinite(opts.time_limit_s)) {
    throw std::invalid_argument("TspOptions.time_limit_s must be finite");
  }
}

// Best order by enumeration; order[0] == start.
std::vector<int> Exhaustive(const TspInstance& instance, const TspOptions& opts) {
  const int n = instance.size();
  std::vector<int> rest;
  for (int i = 0; i < n; ++i) {
    if (i != opts.start_node) rest.push_back(i);
  }
  std::vector<int> best;
  double best_len = std::numeric_limits<double>::infinity();
  std::vector<int> order(n);
  do {
    order[0] = opts.start_node;
    std::copy(rest.begin(), rest.end(), order.begin() + 1);
    const double len = TourLength(instance, order, !opts.open_path);
    if (len < best_len) {
      best_len = len;
      best = order;
    }
  } while (std::next_permutation(rest.begin(), rest.end()));
  return best;
}

// Nearest-neighbour tour over the real nodes from the start, the dummy (if any) last.
std::vector<int> NearestNeighbourTour(const CostView& cost, const Candidates& cand) {
  const int n = cost.real_size();
  std::vector<char> visited(n, 0);
  std::vector<int> unvisited(n);
  std::vector<int> slot(n);
  std::iota(unvisited.begin(), unvisited.end(), 0);
  std::iota(slot.begin(), slot.end(), 0);
  auto take = [&](int v) {
    visited[v] = 1;
    const int s = slot[v];
    const int last = unvisited.back();
    unvisited[s] = last;
    slot[last] = s;
    unvisited.pop_back();
  };
  std::vector<int> order;
  order.reserve(cost.size());
  int cur = cost.start();
  take(cur);
  order.push_back(cur);
  while (!unvisited.empty()) {
    int next = -1;
    for (int j : cand.out[cur]) {
      if (j < n && !visited[j]) {
        next = j;
        break;
      }
    }
    if (next < 0) {
      double best = std::numeric_limits<double>::infinity();
      for (int j : unvisited) {
        const double c = cost(cur, j);
        if (c < best) {
          best = c;
          next = j;
        }
      }
    }
    take(next);
    order.push_back(next);
    cur = next;
  }
  if (cost.has_dummy()) order.push_back(n);
  return order;
}

// Reads the solver's closed tour (dummy included) as the caller's order beginning at start.
std::vector<int> ExtractOrder(const CostView& cost, const std::vector<int>& order) {
  const int m = static_cast<int>(order.size());
  const int start = cost.start();
  const int p = static_cast<int>(std::find(order.begin(), order.end(), start) - order.begin());
  int step = 1;
  if (cost.has_dummy() && order[(p + 1) % m] == cost.real_size()) step = -1;
  std::vector<int> out;
  out.reserve(cost.real_size());
  for (int k = 0; k < m; ++k) {
    const int v = order[((p + step * k) % m + m) % m];
    if (v < cost.real_size()) out.push_back(v);
  }
  return out;
}

TspResult Solve(const TspInstance& instance, const TspOptions& opts,
                const std::vector<int>* initial) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckOptions(instance, opts);
  const int n = instance.size();
  if (initial != nullptr && !IsPermutation(*initial, n)) {
    throw std::invalid_argument("initial tour is not a permutation of 0.." + std::to_string(n - 1));
  }
  TspResult result;
  if (n <= kMaxExhaustive) {
    result.tour = Exhaustive(instance, opts);
    result.status = TspStatus::kOptimal;
  } else {
    const CostView cost(instance, opts.open_path, opts.start_node);
    const Candidates cand = tsp_internal::BuildCandidates(cost, opts);
    std::vector<int> order;
    if (initial != nullptr) {
      const auto it = std::find(initial->begin(), initial->end(), opts.start_node);
      order.assign(it, initial->end());
      order.insert(order.end(), initial->begin(), it);
      if (cost.has_dummy()) order.push_back(n);
    } else {
      order = NearestNeighbourTour(cost, cand);
    }
    tsp_internal::SearchLimits limits;
    limits.has_deadline = opts.time_limit_s > 0.0;
    limits.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(std::max(opts.time_limit_s, 0.0)));
    limits.max_iterations = opts.max_iterations;
    limits.max_stall_iterations = opts.max_stall_iterations;
    const tsp_internal::SearchStats stats =
        instance.symmetric()
            ? tsp_internal::IteratedSymmetricSearch(cost, cand, opts, limits, order)
            : tsp_internal::IteratedAsymmetricSearch(cost, cand, opts, limits, order);
    result.tour = ExtractOrder(cost, order);
    result.iterations = stats.iterations;
    result.status = stats.status;
    result.time_to_best_s = std::chrono::duration<double>(stats.best_at - t0).count();
  }
  result.length = TourLength(instance, result.tour, !opts.open_path);
  result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (result.time_to_best_s <= 0.0) result.time_to_best_s = result.time_s;  // enumerated
  return result;
}

// Whether the n x n row-major matrix equals its transpose; tile by tile (the transposed reads
// stay in cache), up to the first difference.
bool IsSymmetric(int n, const std::vector<double>& m) {
  constexpr int kTile = 64;
  for (int bi = 0; bi < n; bi += kTile) {
    for (int bj = bi; bj < n; bj += kTile) {
      for (int i = bi; i < std::min(n, bi + kTile); ++i) {
        for (int j = std::max(bj, i + 1); j < std::min(n, bj + kTile); ++j) {
          if (m[static_cast<size_t>(i) * n + j] != m[static_cast<size_t>(j) * n + i]) return false;
        }
      }
    }
  }
  return true;
}

}  // namespace

TspInstance TspInstance::FromMatrix(int n, std::vector<double> costs) {
  if (n < 1)
    throw std::invalid_argument("TspInstance: need at least one node, got " + std::to_string(n));
  if (costs.size() != static_cast<size_t>(n) * n) {
    throw std::invalid_argument("TspInstance: cost matrix has " + std::to_string(costs.size()) +
                                " entries, expected " + std::to_string(n) + " x " +
                                std::to_string(n));
  }
  TspInstance inst;
  inst.n_ = n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i != j && !std::isfinite(costs[static_cast<size_t>(i) * n + j])) {
        throw std::invalid_argument("TspInstance: cost(" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is not finite");
      }
    }
  }
  inst.symmetric_ = IsSymmetric(n, costs);
  inst.matrix_ = std::move(costs);
  return inst;
}

TspInstance TspInstance::FromPoints(std::vector<Eigen::Vector2d> points, bool round_to_int) {
  if (points.empty()) throw std::invalid_argument("TspInstance: need at least one point");
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      throw std::invalid_argument("TspInstance: point " + std::to_string(i) + " is not finite");
    }
  }
  TspInstance inst;
  inst.n_ = static_cast<int>(points.size());
  inst.round_ = round_to_int;
  inst.points_ = std::move(points);
  return inst;
}

std::string ToString(TspStatus status) {
  switch (status) {
    case TspStatus::kOptimal:
      return "optimal";
    case TspStatus::kTimeLimit:
      return "time_limit";
    case TspStatus::kIterationLimit:
      return "iteration_limit";
    case TspStatus::kStalled:
      return "stalled";
  }
  return "unknown";
}

TspResult SolveTsp(const TspInstance& instance, const TspOptions& opts) {
  return Solve(instance, opts, nullptr);
}

TspResult ImproveTour(const TspInstance& instance, const std::vector<int>& initial,
                      const TspOptions& opts) {
  return Solve(instance, opts, &initial);
}

double TourLength(const TspInstance& instance, const std::vector<int>& order, bool closed) {
  double len = 0.0;
  for (size_t k = 1; k < order.size(); ++k) len += instance.Cost(order[k - 1], order[k]);
  if (closed && order.size() > 1) len += instance.Cost(order.back(), order.front());
  return len;
}

bool IsPermutation(const std::vector<int>& order, int n) {
  if (static_cast<int>(order.size()) != n) return false;
  std::vector<char> seen(n, 0);
  for (int v : order) {
    if (v < 0 || v >= n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

namespace tsp_internal {

CostView::CostView(const TspInstance& instance, bool open_path, int start)
    : instance_(&instance),
      n_real_(instance.size()),
      n_(instance.size() + (open_path ? 1 : 0)),
      start_(start) {
  double max_cost = 0.0;
  if (instance.has_points()) {
    Eigen::Vector2d lo = instance.points()[0], hi = lo;
    for (const auto& p : instance.points()) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    max_cost = (hi - lo).norm() + 1.0;
  } else {
    for (int i = 0; i < n_real_; ++i) {
      for (int j = 0; j < n_real_; ++j)
        max_cost = std::max(max_cost, std::abs(instance.Cost(i, j)));
    }
  }
  max_cost = std::max(max_cost, 1e-300);
  // Any path is shorter than big, so no improving move ever detaches the dummy from the start.
  big_ = (max_cost + 1.0) * (n_real_ + 1.0);
  eps_ = std::max(1e-9 * max_cost, open_path ? 1e-13 * big_ : 0.0);
}

double CostView::DummyCost(int i, int j) const {
  if (i == j) return 0.0;
  if (symmetric()) {
    const int other = i >= n_real_ ? j : i;
    return other == start_ ? 0.0 : big_;
  }
  if (j >= n_real_) return 0.0;  // x -> dummy: the path ends anywhere.
  return j == start_ ? 0.0 : big_;
}

double ClosedLength(const CostView& cost, const std::vector<int>& order) {
  double len = 0.0;
  for (size_t k = 0; k < order.size(); ++k) {
    len += cost(order[k], order[(k + 1) % order.size()]);
  }
  return len;
}

}  // namespace tsp_internal
}  // namespace asip
