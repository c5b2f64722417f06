// Remap, MergeOutlier and LocalReorder (see clusters.h).
#include "global/clusters.h"

#include <algorithm>
#include <limits>
#include <set>

namespace asip {
namespace {

// Joins consecutive clusters of equal segment.
std::vector<Cluster> Coalesce(const std::vector<Cluster>& in) {
  std::vector<Cluster> out;
  for (const Cluster& c : in) {
    if (c.members.empty()) continue;
    if (!out.empty() && out.back().segment == c.segment) {
      out.back().members.insert(out.back().members.end(), c.members.begin(), c.members.end());
    } else {
      out.push_back(c);
    }
  }
  return out;
}

bool Contiguous(const Cluster& a, const Cluster& b, const std::vector<int>& column_of) {
  std::set<int> cols;
  for (int v : a.members) cols.insert(column_of[v]);
  for (int v : b.members) cols.insert(column_of[v]);
  return *cols.rbegin() - *cols.begin() + 1 == static_cast<int>(cols.size());
}

}  // namespace

std::vector<Cluster> Remap(const std::vector<int>& order, const std::vector<int>& segment_of) {
  std::vector<Cluster> out;
  for (int v : order) {
    if (out.empty() || out.back().segment != segment_of[v]) out.push_back({segment_of[v], {}});
    out.back().members.push_back(v);
  }
  return out;
}

std::vector<Cluster> MergeOutlier(const std::vector<Cluster>& clusters, int tau,
                                  const std::vector<int>& column_of,
                                  const std::function<double(int, int)>& distance) {
  std::vector<Cluster> cs = clusters;
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 0; i < cs.size() && !merged; ++i) {
      if (static_cast<int>(cs[i].members.size()) >= tau) continue;
      double best = std::numeric_limits<double>::infinity();
      size_t target = cs.size();
      for (size_t j = 0; j < cs.size(); ++j) {
        if (j == i || cs[j].segment != cs[i].segment) continue;
        if (!Contiguous(cs[i], cs[j], column_of)) continue;
        double d = std::numeric_limits<double>::infinity();
        for (int a : cs[i].members) {
          for (int b : cs[j].members) d = std::min(d, distance(a, b));
        }
        if (d < best) {
          best = d;
          target = j;
        }
      }
      if (target == cs.size()) continue;
      cs[target].members.insert(cs[target].members.end(), cs[i].members.begin(),
                                cs[i].members.end());
      cs.erase(cs.begin() + static_cast<long>(i));
      cs = Coalesce(cs);
      merged = true;
    }
  }
  return cs;
}

std::vector<Cluster> MergeOutliers(std::vector<Cluster> clusters, const ClusterOptions& options,
                                   const std::vector<int>& column_of,
                                   const std::function<double(int, int)>& distance) {
  for (int tau = options.tau_initial; tau <= options.tau_max; ++tau) {
    clusters = MergeOutlier(clusters, tau, column_of, distance);
  }
  return clusters;
}

std::vector<Cluster> LocalReorder(std::vector<Cluster> clusters,
                                  const OpenPathSolver& solve_open_path) {
  static const std::vector<int> kNone;
  int entry = -1;
  for (size_t i = 0; i < clusters.size(); ++i) {
    const std::vector<int>& next = i + 1 < clusters.size() ? clusters[i + 1].members : kNone;
    clusters[i].members = solve_open_path(entry, clusters[i].members, next);
    entry = clusters[i].members.back();
  }
  return clusters;
}

std::vector<int> Flatten(const std::vector<Cluster>& clusters) {
  std::vector<int> out;
  for (const Cluster& c : clusters) out.insert(out.end(), c.members.begin(), c.members.end());
  return out;
}

}  // namespace asip
