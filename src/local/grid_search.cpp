// 26-connected A* on a lattice around start and goal, with occupancy queried lazily and cached,
// followed by greedy line-of-sight pruning of the node sequence.
#include "local/grid_search.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

namespace asip {

std::string ToString(GridSearchStatus status) {
  switch (status) {
    case GridSearchStatus::kFound:
      return "found";
    case GridSearchStatus::kStartBlocked:
      return "start blocked";
    case GridSearchStatus::kGoalBlocked:
      return "goal blocked";
    case GridSearchStatus::kNoPath:
      return "no path";
    case GridSearchStatus::kLimit:
      return "expansion limit";
  }
  return "unknown";
}

bool LineFree(const Vec3& a, const Vec3& b, const std::function<bool(const Vec3&)>& occupied,
              double step) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int i = 0; i <= n; ++i) {
    if (occupied(a + (b - a) * (static_cast<double>(i) / n))) return false;
  }
  return true;
}

namespace {

// The lattice of the search box: node (i, j, k) sits at origin + (i, j, k) * resolution.
class Lattice {
 public:
  Lattice(const Vec3& lo, const Vec3& hi, double res,
          const std::function<bool(const Vec3&)>& occupied)
      : origin_(lo), res_(res), occupied_(occupied) {
    for (int a = 0; a < 3; ++a) {
      size_[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / res)) + 1);
    }
    state_.assign(static_cast<size_t>(size_[0]) * size_[1] * size_[2], kUnknown);
  }
  int64_t count() const { return static_cast<int64_t>(state_.size()); }
  Vec3 Position(int64_t id) const {
    const int i = static_cast<int>(id % size_[0]);
    const int j = static_cast<int>((id / size_[0]) % size_[1]);
    const int k = static_cast<int>(id / (static_cast<int64_t>(size_[0]) * size_[1]));
    return origin_ + Vec3(i, j, k) * res_;
  }
  // Id of (i, j, k), or -1 outside.
  int64_t Id(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= size_[0] || j >= size_[1] || k >= size_[2]) return -1;
    return i + static_cast<int64_t>(size_[0]) * (j + static_cast<int64_t>(size_[1]) * k);
  }
  void Index(int64_t id, int* i, int* j, int* k) const {
    *i = static_cast<int>(id % size_[0]);
    *j = static_cast<int>((id / size_[0]) % size_[1]);
    *k = static_cast<int>(id / (static_cast<int64_t>(size_[0]) * size_[1]));
  }
  bool Free(int64_t id) {
    uint8_t& s = state_[id];
    if (s == kUnknown) s = occupied_(Position(id)) ? kOccupied : kFree;
    return s == kFree;
  }
  // Free node nearest to p within radius whose straight connection to p is free, or -1.
  int64_t Snap(const Vec3& p, double radius, double step) {
    const Vec3 rel = (p - origin_) / res_;
    const int r = static_cast<int>(std::ceil(radius / res_));
    int64_t best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    const int ci = static_cast<int>(std::lround(rel.x()));
    const int cj = static_cast<int>(std::lround(rel.y()));
    const int ck = static_cast<int>(std::lround(rel.z()));
    for (int i = ci - r; i <= ci + r; ++i) {
      for (int j = cj - r; j <= cj + r; ++j) {
        for (int k = ck - r; k <= ck + r; ++k) {
          const int64_t id = Id(i, j, k);
          if (id < 0) continue;
          const double d = (Position(id) - p).norm();
          if (d > radius || d >= best_d || !Free(id)) continue;
          if (!occupied_(p) && !LineFree(p, Position(id), occupied_, step)) continue;
          best = id;
          best_d = d;
        }
      }
    }
    return best;
  }

 private:
  static constexpr uint8_t kUnknown = 0, kFree = 1, kOccupied = 2;
  Vec3 origin_;
  double res_;
  const std::function<bool(const Vec3&)>& occupied_;
  int size_[3];
  std::vector<uint8_t> state_;
};

// A search box larger than max_lattice_nodes gets its spacing scaled by the cube root of the
// excess times this, so that rounding the node counts down cannot leave it above the cap.
constexpr double kCoarseningMargin = 1.01;
// Slack on an open-list entry's key before it counts as stale, m.
constexpr double kStaleKeySlack_m = 1e-9;

// The lattice's corner, far corner and spacing: the bounding box of start and goal grown by
// bounds_margin, clipped to the height band, coarsened when it would exceed the node cap.
struct SearchBox {
  Vec3 lo, hi;     ///< corners, m
  double res = 0;  ///< lattice spacing, m
};

SearchBox BoxAround(const Vec3& start, const Vec3& goal, const GridSearchOptions& o) {
  SearchBox box;
  Vec3& lo = box.lo;
  Vec3& hi = box.hi;
  lo = start.cwiseMin(goal).array() - o.bounds_margin;
  hi = start.cwiseMax(goal).array() + o.bounds_margin;
  lo.z() = std::max(lo.z(), std::min(o.z_min, std::min(start.z(), goal.z())));
  hi.z() = std::min(hi.z(), std::max(o.z_max, std::max(start.z(), goal.z())));
  double res = o.resolution;
  const Vec3 extent = (hi - lo).cwiseMax(0.0);
  const double lattice_nodes = ((extent / res).array().floor() + 1.0).prod();
  if (lattice_nodes > static_cast<double>(o.max_lattice_nodes)) {
    res *=
        std::cbrt(lattice_nodes / static_cast<double>(std::max<int64_t>(1, o.max_lattice_nodes))) *
        kCoarseningMargin;
  }
  box.res = res;
  return box;
}

// A* over the 26-connected lattice from node s to node g. Returns kFound with *parent
// holding the search tree, kNoPath or kLimit; counts expansions in *expansions.
GridSearchStatus AStar(Lattice& lattice, int64_t s, int64_t g, double res, int64_t max_expansions,
                       std::unordered_map<int64_t, int64_t>* parent, int64_t* expansions) {
  const Vec3 goal_node = lattice.Position(g);
  std::unordered_map<int64_t, double> cost;
  using Entry = std::pair<double, int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[s] = 0.0;
  open.push({(lattice.Position(s) - goal_node).norm(), s});
  while (!open.empty()) {
    const auto [f, id] = open.top();
    open.pop();
    const double c = cost[id];
    if (f > c + (lattice.Position(id) - goal_node).norm() + kStaleKeySlack_m) continue;  // stale
    if (id == g) return GridSearchStatus::kFound;
    if (++*expansions > max_expansions) return GridSearchStatus::kLimit;
    int i, j, k;
    lattice.Index(id, &i, &j, &k);
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        for (int dk = -1; dk <= 1; ++dk) {
          if (di == 0 && dj == 0 && dk == 0) continue;
          const int64_t nb = lattice.Id(i + di, j + dj, k + dk);
          if (nb < 0 || !lattice.Free(nb)) continue;
          const double nc = c + res * std::sqrt(di * di + dj * dj + dk * dk);
          auto it = cost.find(nb);
          if (it != cost.end() && it->second <= nc) continue;
          cost[nb] = nc;
          (*parent)[nb] = id;
          open.push({nc + (lattice.Position(nb) - goal_node).norm(), nb});
        }
      }
    }
  }
  return GridSearchStatus::kNoPath;
}

// Start, the lattice nodes from s to g along the search tree, goal.
std::vector<Vec3> TraceBack(const Lattice& lattice, std::unordered_map<int64_t, int64_t>& parent,
                            int64_t s, int64_t g, const Vec3& start, const Vec3& goal) {
  std::vector<Vec3> nodes = {goal};
  for (int64_t id = g;; id = parent[id]) {
    nodes.push_back(lattice.Position(id));
    if (id == s) break;
  }
  nodes.push_back(start);
  std::reverse(nodes.begin(), nodes.end());
  return nodes;
}

// Greedy pruning: from each kept point jump to the farthest node still in sight.
std::vector<Vec3> Shorten(const std::vector<Vec3>& nodes,
                          const std::function<bool(const Vec3&)>& occupied, double line_step) {
  std::vector<Vec3> path = {nodes.front()};
  size_t cur = 0;
  while (cur + 1 < nodes.size()) {
    size_t next = cur + 1;
    for (size_t cand = nodes.size() - 1; cand > cur + 1; --cand) {
      if (LineFree(nodes[cur], nodes[cand], occupied, line_step)) {
        next = cand;
        break;
      }
    }
    path.push_back(nodes[next]);
    cur = next;
  }
  return path;
}

}  // namespace

GridSearchResult GridSearch(const Vec3& start, const Vec3& goal,
                            const std::function<bool(const Vec3&)>& occupied,
                            const GridSearchOptions& o) {
  if (!(o.resolution > 0.0) || !(o.line_step > 0.0)) {
    throw std::invalid_argument(fmt::format(
        "GridSearch: resolution {} and line_step {} must be > 0", o.resolution, o.line_step));
  }
  GridSearchResult result;
  if (LineFree(start, goal, occupied, o.line_step)) {
    result.status = GridSearchStatus::kFound;
    result.path = {start, goal};
    return result;
  }
  const SearchBox box = BoxAround(start, goal, o);
  Lattice lattice(box.lo, box.hi, box.res, occupied);
  const int64_t s = lattice.Snap(start, o.snap_radius, o.line_step);
  if (s < 0) {
    result.status = GridSearchStatus::kStartBlocked;
    return result;
  }
  const int64_t g = lattice.Snap(goal, o.snap_radius, o.line_step);
  if (g < 0) {
    result.status = GridSearchStatus::kGoalBlocked;
    return result;
  }
  std::unordered_map<int64_t, int64_t> parent;
  result.status = AStar(lattice, s, g, box.res, o.max_expansions, &parent, &result.expansions);
  if (result.status != GridSearchStatus::kFound) return result;
  std::vector<Vec3> nodes = TraceBack(lattice, parent, s, g, start, goal);
  result.path = o.shorten ? Shorten(nodes, occupied, o.line_step) : std::move(nodes);
  return result;
}

}  // namespace asip
