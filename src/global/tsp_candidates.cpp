// Candidate (neighbour) lists for the TSP local search: K nearest plus nearest-per-quadrant points
// found through a uniform grid for planar instances, partial sorts of the rows for matrices.
#include <algorithm>
#include <cmath>
#include <utility>

#include "global/tsp_internal.h"

namespace asip::tsp_internal {
namespace {

struct Near {
  double d2;
  int j;
  bool operator<(const Near& o) const { return d2 < o.d2 || (d2 == o.d2 && j < o.j); }
};

// Keeps the `cap` smallest entries of `list`, sorted.
void Offer(std::vector<Near>& list, size_t cap, Near x) {
  if (cap == 0) return;
  if (list.size() == cap && !(x < list.back())) return;
  auto it = std::upper_bound(list.begin(), list.end(), x);
  list.insert(it, x);
  if (list.size() > cap) list.pop_back();
}

int Quadrant(double dx, double dy) {
  if (dx >= 0 && dy > 0) return 0;
  if (dx < 0 && dy >= 0) return 1;
  if (dx <= 0 && dy < 0) return 2;
  return 3;  // dx > 0 && dy <= 0, or the same point
}

// Sorts `ids` by cost from i (ties by index) and removes duplicates.
void SortByCost(const CostView& cost, int i, std::vector<int>& ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::sort(ids.begin(), ids.end(), [&](int a, int b) {
    const double ca = cost(i, a), cb = cost(i, b);
    return ca < cb || (ca == cb && a < b);
  });
}

// Floor on the bounding-box area (squared point units) that sets the grid's cell side: keeps
// the side positive when the points span almost no area.
constexpr double kMinGridArea = 1e-300;
// Points per grid cell the grid aims at.
constexpr double kPointsPerCell = 2.0;

// A uniform grid of square cells over the points' bounding box, points bucketed by cell.
struct PointGrid {
  Eigen::Vector2d lo;      ///< corner of cell (0, 0)
  double cs = 1.0;         ///< cell side
  int gx = 1, gy = 1;      ///< cells along x and y
  std::vector<int> start;  ///< per cell c: its points are items[start[c]] .. items[start[c+1]-1]
  std::vector<int> items;  ///< point indices, cell by cell

  void CellOf(const Eigen::Vector2d& p, int& cx, int& cy) const {
    cx = std::clamp(static_cast<int>((p.x() - lo.x()) / cs), 0, gx - 1);
    cy = std::clamp(static_cast<int>((p.y() - lo.y()) / cs), 0, gy - 1);
  }
};

// The grid over pts, about kPointsPerCell points per cell, at most 4n + 1 cells a side.
PointGrid BucketPoints(const std::vector<Eigen::Vector2d>& pts) {
  const int n = static_cast<int>(pts.size());
  PointGrid g;
  Eigen::Vector2d lo = pts[0], hi = pts[0];
  for (const auto& p : pts) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  g.lo = lo;
  const double w = hi.x() - lo.x(), h = hi.y() - lo.y();
  double cs = std::sqrt(std::max(w * h, kMinGridArea) / std::max(1.0, n / kPointsPerCell));
  if (w * h <= 0.0) cs = std::max(w, h) / std::max(1.0, n / kPointsPerCell);
  if (!(cs > 0.0)) cs = 1.0;
  g.cs = cs;
  g.gx = std::min(static_cast<int>(w / cs) + 1, 4 * n + 1);
  g.gy = std::min(static_cast<int>(h / cs) + 1, 4 * n + 1);
  g.start.assign(static_cast<size_t>(g.gx) * g.gy + 1, 0);
  g.items.resize(n);
  for (int i = 0; i < n; ++i) {
    int cx, cy;
    g.CellOf(pts[i], cx, cy);
    ++g.start[static_cast<size_t>(cy) * g.gx + cx + 1];
  }
  for (size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (int i = 0; i < n; ++i) {
    int cx, cy;
    g.CellOf(pts[i], cx, cy);
    g.items[fill[static_cast<size_t>(cy) * g.gx + cx]++] = i;
  }
  return g;
}

// The want_k nearest points to point i (*best) and the q nearest in each quadrant around it
// (quad), searched ring by ring of grid cells until no farther ring can improve them.
void NearestAround(const PointGrid& g, const std::vector<Eigen::Vector2d>& pts, int i,
                   size_t want_k, int q, std::vector<Near>* best, std::vector<Near> quad[4]) {
  best->clear();
  for (int d = 0; d < 4; ++d) quad[d].clear();
  int cx, cy;
  g.CellOf(pts[i], cx, cy);
  auto visit = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= g.gx || y >= g.gy) return;
    const size_t c = static_cast<size_t>(y) * g.gx + x;
    for (int s = g.start[c]; s < g.start[c + 1]; ++s) {
      const int j = g.items[s];
      if (j == i) continue;
      const Eigen::Vector2d d = pts[j] - pts[i];
      const Near nr{d.squaredNorm(), j};
      Offer(*best, want_k, nr);
      Offer(quad[Quadrant(d.x(), d.y())], q, nr);
    }
  };
  const int r_max = std::max(g.gx, g.gy);
  for (int r = 0; r <= r_max; ++r) {
    if (r == 0) {
      visit(cx, cy);
    } else {
      for (int x = cx - r; x <= cx + r; ++x) {
        visit(x, cy - r);
        visit(x, cy + r);
      }
      for (int y = cy - r + 1; y <= cy + r - 1; ++y) {
        visit(cx - r, y);
        visit(cx + r, y);
      }
    }
    // Every point in a farther ring is at least r cells away.
    const double lim = (r * g.cs) * (r * g.cs);
    bool done = best->size() == want_k && (want_k == 0 || best->back().d2 <= lim);
    for (int d = 0; d < 4; ++d) {
      done = done && static_cast<int>(quad[d].size()) == q && (q == 0 || quad[d].back().d2 <= lim);
    }
    if (done) break;
  }
}

// Candidates of each point of a planar instance: its k nearest points and the q nearest in each
// quadrant around it, sorted by cost.
std::vector<std::vector<int>> PlanarCandidates(const CostView& cost, int k, int q) {
  const auto& pts = cost.instance().points();
  const int n = static_cast<int>(pts.size());
  const PointGrid grid = BucketPoints(pts);
  const size_t want_k = std::min<size_t>(k, n - 1);
  std::vector<std::vector<int>> out(n);
  std::vector<Near> best;
  std::vector<Near> quad[4];
  for (int i = 0; i < n; ++i) {
    NearestAround(grid, pts, i, want_k, q, &best, quad);
    for (const auto& nr : best) out[i].push_back(nr.j);
    for (const auto& qd : quad) {
      for (const auto& nr : qd) out[i].push_back(nr.j);
    }
    SortByCost(cost, i, out[i]);
  }
  return out;
}

// The k cheapest j for each i, by cost(i, j) (out) or cost(j, i) (in).
std::vector<std::vector<int>> MatrixCandidates(const CostView& cost, int k, bool incoming) {
  const int n = cost.size();
  const int want = std::min(k, n - 1);
  std::vector<std::vector<int>> lists(n);
  std::vector<Near> row;
  for (int i = 0; i < n; ++i) {
    row.clear();
    for (int j = 0; j < n; ++j) {
      if (j != i) row.push_back({incoming ? cost(j, i) : cost(i, j), j});
    }
    std::partial_sort(row.begin(), row.begin() + want, row.end());
    for (int t = 0; t < want; ++t) lists[i].push_back(row[t].j);
  }
  return lists;
}

}  // namespace

Candidates BuildCandidates(const CostView& cost, const TspOptions& opts) {
  Candidates cand;
  if (cost.instance().has_points()) {
    cand.out = PlanarCandidates(cost, opts.neighbours, opts.quadrant_neighbours);
    if (cost.has_dummy()) {
      const int dummy = cost.real_size();
      cand.out[cost.start()].insert(cand.out[cost.start()].begin(), dummy);
      cand.out.push_back({cost.start()});
    }
  } else {
    const int k = cost.symmetric() ? opts.neighbours : opts.asymmetric_neighbours;
    cand.out = MatrixCandidates(cost, k, false);
  }
  return cand;
}

}  // namespace asip::tsp_internal
