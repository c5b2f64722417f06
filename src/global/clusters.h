// The post-processing of the paper's Algorithm 1: Remap a TSP tour into clusters of
// consecutive same-segment viewpoints, MergeOutlier small clusters into a contiguous
// neighbour of the same segment (tau loop), and LocalReorder inside each cluster.
#pragma once

#include <functional>
#include <vector>

namespace asip {

/// A run of viewpoints of one source segment, in visiting order.
struct Cluster {
  int segment = -1;
  std::vector<int> members;  ///< viewpoint indices
};

struct ClusterOptions {
  int tau_initial = 2;  ///< first outlier threshold: clusters smaller than this merge (viewpoints)
  int tau_max = 3;      ///< last threshold of the tau loop (viewpoints)
};

/// Consecutive viewpoints of the same segment (segment_of[v]) form one cluster.
std::vector<Cluster> Remap(const std::vector<int>& order, const std::vector<int>& segment_of);

/// One MergeOutlier pass with threshold tau: each cluster with fewer than tau members is moved
/// into the nearest other cluster of its segment whose members together with it occupy a
/// contiguous range of the segment's column indices (column_of[v]); `distance(a, b)` between
/// viewpoints decides "nearest" (smallest distance between any two members). Clusters left
/// consecutive with equal segments are joined. Deterministic: ties go to the earlier cluster.
std::vector<Cluster> MergeOutlier(const std::vector<Cluster>& clusters, int tau,
                                  const std::vector<int>& column_of,
                                  const std::function<double(int, int)>& distance);

/// MergeOutlier for tau = tau_initial .. tau_max.
std::vector<Cluster> MergeOutliers(std::vector<Cluster> clusters, const ClusterOptions& options,
                                   const std::vector<int>& column_of,
                                   const std::function<double(int, int)>& distance);

/// Reorders the members of each cluster to shorten travel, keeping the cluster order: each
/// cluster becomes an open path from the previous cluster's last viewpoint (entry = -1 for the
/// start) toward the next cluster (`next`, empty for the last), solved by
/// `solve_open_path(entry, members, next)` which returns the members in order.
using OpenPathSolver = std::function<std::vector<int>(int entry, const std::vector<int>& members,
                                                      const std::vector<int>& next)>;
std::vector<Cluster> LocalReorder(std::vector<Cluster> clusters,
                                  const OpenPathSolver& solve_open_path);

/// The viewpoint order of a cluster sequence.
std::vector<int> Flatten(const std::vector<Cluster>& clusters);

}  // namespace asip
