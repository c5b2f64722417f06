// Travelling-salesman solver: closed tours and fixed-start open paths over symmetric or asymmetric
// costs, by an iterated local search (2-opt/LK chains, Or-opt, or-3opt, double-bridge kicks).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace asip {

/// Travel costs between the n nodes of a TSP: either a dense matrix (any finite costs, possibly
/// asymmetric) or points in the plane with Euclidean costs, optionally rounded as TSPLIB's EUC_2D
/// does (nint). Integer costs stay exact: every length is a sum of doubles that hold integers.
class TspInstance {
 public:
  /// `costs` is row-major, costs[i * n + j] = cost of travelling from i to j. The diagonal is
  /// ignored. @throws std::invalid_argument if n < 1, the size is not n * n, or a cost is not
  /// finite.
  static TspInstance FromMatrix(int n, std::vector<double> costs);

  /// Euclidean costs between `points`; `round_to_int` applies TSPLIB's nint(sqrt(dx^2 + dy^2)).
  /// @throws std::invalid_argument if there are no points or a coordinate is not finite.
  static TspInstance FromPoints(std::vector<Eigen::Vector2d> points, bool round_to_int = false);

  int size() const { return n_; }
  /// True when Cost(i, j) == Cost(j, i) for all i, j (always true for points).
  bool symmetric() const { return symmetric_; }
  bool has_points() const { return !points_.empty(); }
  bool rounds_to_int() const { return round_; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// The cost matrix of FromMatrix, row-major n x n (empty for points).
  const std::vector<double>& matrix() const { return matrix_; }

  /// Cost of travelling from node i to node j (0 when i == j).
  double Cost(int i, int j) const {
    if (i == j) return 0.0;
    if (points_.empty()) return matrix_[static_cast<size_t>(i) * n_ + j];
    const double d = (points_[i] - points_[j]).norm();
    return round_ ? static_cast<double>(static_cast<int64_t>(d + 0.5)) : d;
  }

 private:
  int n_ = 0;
  bool symmetric_ = true;
  bool round_ = false;
  std::vector<double> matrix_;
  std::vector<Eigen::Vector2d> points_;
};

/// How a solve ended.
enum class TspStatus {
  kOptimal,         ///< proven optimal (tiny instances are enumerated exhaustively)
  kTimeLimit,       ///< stopped by TspOptions::time_limit_s
  kIterationLimit,  ///< stopped by TspOptions::max_iterations
  kStalled,         ///< stopped by TspOptions::max_stall_iterations
};
std::string ToString(TspStatus status);

struct TspOptions {
  /// Wall-clock budget of the whole solve [s]; <= 0 means no time limit.
  double time_limit_s = 1.0;
  /// Number of perturbation rounds (kick + local search) of the iterated local search; 0 runs the
  /// local search only; < 0 means no limit. Use this rather than the time limit for determinism.
  int64_t max_iterations = -1;
  /// Stop after this many consecutive rounds without a shorter tour; < 0 means no limit.
  int64_t max_stall_iterations = -1;
  /// Seed of the random kicks; a given seed and iteration limit give the same tour.
  uint64_t seed = 1;
  /// Size of each node's candidate list: its K cheapest neighbours [nodes].
  int neighbours = 8;
  /// Candidate list size for asymmetric costs: the K cheapest outgoing arcs [nodes].
  int asymmetric_neighbours = 10;
  /// Extra candidates for planar instances: this many nearest points per quadrant [nodes].
  int quadrant_neighbours = 2;
  /// Maximum number of 2-opt steps in one LK-style chain (2 = 3-opt sequential moves).
  int max_chain_depth = 6;
  /// Longest segment the Or-opt move relocates [nodes].
  int or_opt_max_segment = 3;
  /// The double-bridge kick exchanges two adjacent tour segments, each at most this long [nodes].
  int kick_max_segment = 50;
  /// Threshold accepting: a round's tour is kept if at most this times the mean cheapest-edge
  /// cost longer than the current one (the best tour is always kept); 0 accepts only shorter or
  /// equal tours.
  double accept_worse = 0.3;
  /// Open path: the tour starts at `start_node` and does not return to it.
  bool open_path = false;
  /// First node of the returned order (the take-off for an open path).
  int start_node = 0;
};

struct TspResult {
  /// Visiting order, a permutation of 0..n-1 beginning with TspOptions::start_node.
  std::vector<int> tour;
  /// Total cost of `tour`, including the return edge unless it is an open path.
  double length = 0.0;
  /// Perturbation rounds performed.
  int64_t iterations = 0;
  /// Wall-clock time of the solve [s].
  double time_s = 0.0;
  /// Wall-clock time until the returned tour was found [s] (<= time_s): the figure to compare
  /// with other solvers, since the search goes on until a limit stops it.
  double time_to_best_s = 0.0;
  TspStatus status = TspStatus::kIterationLimit;
};

/// Finds a short tour (or open path from opts.start_node). @throws std::invalid_argument on bad
/// options (start node out of range, non-positive candidate list size, ...).
TspResult SolveTsp(const TspInstance& instance, const TspOptions& opts = {});

/// As SolveTsp, but starts from `initial` (a permutation of 0..n-1) instead of a nearest-neighbour
/// tour; the result is never longer than `initial`. @throws std::invalid_argument if `initial` is
/// not a permutation.
TspResult ImproveTour(const TspInstance& instance, const std::vector<int>& initial,
                      const TspOptions& opts = {});

/// Cost of visiting `order` (closed: plus the edge back to order.front()).
double TourLength(const TspInstance& instance, const std::vector<int>& order, bool closed = true);

/// True when `order` holds each of 0..n-1 exactly once.
bool IsPermutation(const std::vector<int>& order, int n);

}  // namespace asip
