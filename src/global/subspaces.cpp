// Free-space decomposition into sub-spaces (see subspaces.h).
#include "global/subspaces.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>

#include "global/tsp.h"

namespace asip {
namespace {

// Number of tiles along an extent: the extent divided evenly into tiles of about tile_m.
int TileCount(double extent_m, double tile_m) {
  return std::max(1, static_cast<int>(std::lround(extent_m / tile_m)));
}

// Labels the 4-connected pieces of free cells that share a tile; returns the piece count.
int LabelPieces(const FreeGrid& grid, const std::vector<int>& tile_of,
                std::vector<int32_t>* label) {
  const int nx = grid.nx(), ny = grid.ny();
  label->assign(static_cast<size_t>(nx) * ny, -1);
  int pieces = 0;
  std::vector<int64_t> stack;
  for (int64_t seed = 0; seed < static_cast<int64_t>(label->size()); ++seed) {
    if ((*label)[seed] >= 0 || tile_of[seed] < 0) continue;
    (*label)[seed] = pieces;
    stack.push_back(seed);
    while (!stack.empty()) {
      const int64_t k = stack.back();
      stack.pop_back();
      const int ix = static_cast<int>(k % nx), iy = static_cast<int>(k / nx);
      const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        const int jx = ix + dx[d], jy = iy + dy[d];
        if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
        const int64_t j = static_cast<int64_t>(jy) * nx + jx;
        if ((*label)[j] >= 0 || tile_of[j] != tile_of[seed]) continue;
        (*label)[j] = pieces;
        stack.push_back(j);
      }
    }
    ++pieces;
  }
  return pieces;
}

// Slack on the smallest piece size in cells, so that an area that is a whole number of cells
// in exact arithmetic does not round up through floating-point error.
constexpr double kCellCountSlack = 1e-9;

// Throws for a non-positive tile side or a negative merge area.
void CheckSubspaceOptions(const SubspaceOptions& o) {
  if (!(o.tile_m > 0 && std::isfinite(o.tile_m))) {
    throw std::invalid_argument(fmt::format("tile_m: {} must be positive", o.tile_m));
  }
  if (!(o.min_area_m2 >= 0 && std::isfinite(o.min_area_m2))) {
    throw std::invalid_argument(fmt::format("min_area_m2: {} must not be negative", o.min_area_m2));
  }
}

// Per cell (iy * nx + ix): the tile holding a free cell, -1 for solid cells. The extent is
// divided evenly into tiles of about tile_m; a cell belongs to the tile holding its centre.
std::vector<int> TileOfCells(const FreeGrid& grid, double tile_m) {
  const int nx = grid.nx(), ny = grid.ny();
  const double res = grid.resolution();
  const int tx = TileCount(nx * res, tile_m), ty = TileCount(ny * res, tile_m);
  const double tw = nx * res / tx, th = ny * res / ty;
  std::vector<int> tile_of(static_cast<size_t>(nx) * ny, -1);
  for (int iy = 0; iy < ny; ++iy) {
    const int ty_i = std::min(ty - 1, static_cast<int>((iy + 0.5) * res / th));
    for (int ix = 0; ix < nx; ++ix) {
      if (!grid.IsFree(Cell{ix, iy})) continue;
      const int tx_i = std::min(tx - 1, static_cast<int>((ix + 0.5) * res / tw));
      tile_of[static_cast<size_t>(iy) * nx + ix] = ty_i * tx + tx_i;
    }
  }
  return tile_of;
}

// Sizes of the pieces and the cell edges each pair of adjacent pieces shares.
struct PieceAdjacency {
  std::vector<int64_t> size;                   ///< per piece: its cells
  std::vector<std::map<int, int64_t>> border;  ///< per piece: shared cell edges per neighbour
};

// Piece sizes and shared cell edges between pieces.
PieceAdjacency AdjacencyOf(const FreeGrid& grid, const std::vector<int32_t>& piece, int pieces) {
  const int nx = grid.nx(), ny = grid.ny();
  PieceAdjacency adj;
  adj.size.assign(pieces, 0);
  adj.border.resize(pieces);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      const int a = piece[static_cast<size_t>(iy) * nx + ix];
      if (a < 0) continue;
      ++adj.size[a];
      const int right = ix + 1 < nx ? piece[static_cast<size_t>(iy) * nx + ix + 1] : -1;
      const int up = iy + 1 < ny ? piece[static_cast<size_t>(iy + 1) * nx + ix] : -1;
      for (int b : {right, up}) {
        if (b < 0 || b == a) continue;
        ++adj.border[a][b];
        ++adj.border[b][a];
      }
    }
  }
  return adj;
}

// Root of piece i in the union-find `parent`, compressing the path.
int Root(std::vector<int>& parent, int i) {
  return parent[i] == i ? i : parent[i] = Root(parent, parent[i]);
}

// Merges pieces of fewer than min_cells cells, smallest first (ties: lower id), into the
// neighbour sharing the most cell edges; returns the union-find parents of the pieces.
std::vector<int> MergeSmallPieces(int64_t min_cells, PieceAdjacency* adj) {
  std::vector<int64_t>& size = adj->size;
  std::vector<std::map<int, int64_t>>& border = adj->border;
  const int pieces = static_cast<int>(size.size());
  std::vector<int> parent(pieces);
  for (int i = 0; i < pieces; ++i) parent[i] = i;
  using Entry = std::pair<int64_t, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> small;
  for (int i = 0; i < pieces; ++i) {
    if (size[i] < min_cells) small.push({size[i], i});
  }
  while (!small.empty()) {
    const auto [s, a] = small.top();
    small.pop();
    if (Root(parent, a) != a || size[a] != s) continue;  // stale entry
    std::map<int, int64_t> shared;
    for (const auto& [b, n] : border[a]) {
      const int rb = Root(parent, b);
      if (rb != a) shared[rb] += n;
    }
    int best = -1;
    int64_t best_n = 0;
    for (const auto& [b, n] : shared) {
      if (n > best_n) {
        best_n = n;
        best = b;
      }
    }
    if (best < 0) continue;  // an isolated piece stays a sub-space of its own
    parent[a] = best;
    size[best] += size[a];
    for (const auto& [b, n] : shared) {
      if (b != best) border[best][b] += n;
    }
    border[a].clear();
    if (size[best] < min_cells) small.push({size[best], best});
  }
  return parent;
}

// Final labels in raster order of each sub-space's first cell, with the cell counts; *sum
// receives each sub-space's sum of cell centres, m.
Subspaces NumberSubspaces(const FreeGrid& grid, const std::vector<int32_t>& piece,
                          std::vector<int> parent, std::vector<Vec2>* sum) {
  const int nx = grid.nx();
  Subspaces out;
  out.nx = nx;
  out.ny = grid.ny();
  out.resolution_m = grid.resolution();
  out.origin = grid.origin();
  out.label.assign(piece.size(), -1);
  std::vector<int> final_of(parent.size(), -1);
  for (size_t k = 0; k < piece.size(); ++k) {
    if (piece[k] < 0) continue;
    const int root = Root(parent, piece[k]);
    if (final_of[root] < 0) {
      final_of[root] = out.count();
      out.cells.push_back(0);
      sum->push_back(Vec2::Zero());
    }
    const int f = final_of[root];
    out.label[k] = f;
    ++out.cells[f];
    (*sum)[f] += grid.CentreOf({static_cast<int>(k % nx), static_cast<int>(k / nx)});
  }
  return out;
}

// Representative point of each sub-space: the member cell nearest the mean (a free point even
// when the sub-space is not convex), and its FreeGrid component.
void PlaceCentres(const FreeGrid& grid, const std::vector<Vec2>& sum, Subspaces* out) {
  const int nx = grid.nx();
  out->centre.assign(out->count(), Vec2::Zero());
  out->component.assign(out->count(), -1);
  std::vector<double> best_d(out->count(), std::numeric_limits<double>::infinity());
  for (size_t k = 0; k < out->label.size(); ++k) {
    const int f = out->label[k];
    if (f < 0) continue;
    const Cell c{static_cast<int>(k % nx), static_cast<int>(k / nx)};
    const Vec2 p = grid.CentreOf(c);
    const double d = (p - sum[f] / static_cast<double>(out->cells[f])).squaredNorm();
    if (d < best_d[f]) {
      best_d[f] = d;
      out->centre[f] = p;
      out->component[f] = grid.ComponentOf(c);
    }
  }
}

}  // namespace

nlohmann::ordered_json SubspaceOptionsToJson(const SubspaceOptions& o) {
  return {{"tile_m", o.tile_m}, {"min_area_m2", o.min_area_m2}};
}

nlohmann::ordered_json SubspaceTourOptionsToJson(const SubspaceTourOptions& o) {
  return {{"global_iterations", o.global_iterations},
          {"local_iterations_per_node", o.local_iterations_per_node},
          {"local_min_iterations", o.local_min_iterations},
          {"exit_toward_next", o.exit_toward_next},
          {"seed", o.seed}};
}

int Subspaces::Of(const Vec2& p) const {
  const Vec2 u = (p - origin) / resolution_m;
  if (!(u.x() >= 0 && u.y() >= 0 && u.x() < nx && u.y() < ny)) return -1;
  const int ix = static_cast<int>(u.x()), iy = static_cast<int>(u.y());
  return label[static_cast<size_t>(iy) * nx + ix];
}

Subspaces DecomposeFreeSpace(const FreeGrid& grid, const SubspaceOptions& o) {
  CheckSubspaceOptions(o);
  const std::vector<int> tile_of = TileOfCells(grid, o.tile_m);
  std::vector<int32_t> piece;
  const int pieces = LabelPieces(grid, tile_of, &piece);
  PieceAdjacency adj = AdjacencyOf(grid, piece, pieces);
  const double res = grid.resolution();
  const int64_t min_cells =
      static_cast<int64_t>(std::ceil(o.min_area_m2 / (res * res) - kCellCountSlack));
  std::vector<int> parent = MergeSmallPieces(min_cells, &adj);
  std::vector<Vec2> sum;
  Subspaces out = NumberSubspaces(grid, piece, std::move(parent), &sum);
  PlaceCentres(grid, sum, &out);
  return out;
}

namespace {

// An unreachable pair costs this many times the largest finite cost (at least 1 m).
constexpr double kUnreachableCostFactor = 1e3;

// Finite stand-in for unreachable pairs, so that the solver still returns an order.
double LargeCost(const std::vector<double>& cost) {
  double big = 1.0;
  for (double c : cost) {
    if (std::isfinite(c)) big = std::max(big, c);
  }
  return kUnreachableCostFactor * big;
}

std::vector<int> Solve(const std::vector<double>& m, int size, bool open, int64_t iterations,
                       const SubspaceTourOptions& o) {
  TspOptions t;
  t.open_path = open;
  t.start_node = 0;
  t.seed = o.seed;
  t.max_iterations = iterations;
  t.time_limit_s = o.time_limit_s;
  return SolveTsp(TspInstance::FromMatrix(size, m), t).tour;
}

}  // namespace

std::vector<double> SubspaceTravelMatrix(const TravelGraph& travel, const Vec3& start,
                                         const std::vector<Vec3>& viewpoints,
                                         const Subspaces& subspaces) {
  std::vector<Vec3> pts = {start};
  pts.insert(pts.end(), viewpoints.begin(), viewpoints.end());
  for (const Vec2& c : subspaces.centre) pts.emplace_back(c.x(), c.y(), start.z());
  return travel.DistanceMatrix(pts);
}

std::vector<int> OrderSubspaces(const std::vector<double>& cost, int n_subspaces,
                                const std::vector<int>& subspaces, const SubspaceTourOptions& o) {
  const size_t n = static_cast<size_t>(n_subspaces) + 1;
  if (n_subspaces < 0 || cost.size() != n * n) {
    throw std::invalid_argument(
        fmt::format("cost: {} entries, expected (1 + {} sub-spaces)^2", cost.size(), n_subspaces));
  }
  for (int k : subspaces) {
    if (k < 0 || k >= n_subspaces) {
      throw std::invalid_argument(fmt::format("subspaces: {} is not in 0..{}", k, n_subspaces - 1));
    }
  }
  if (subspaces.empty()) return {};
  const double big = LargeCost(cost);
  const int m = static_cast<int>(subspaces.size()) + 1;
  std::vector<size_t> node = {0};
  for (int k : subspaces) node.push_back(static_cast<size_t>(k) + 1);
  std::vector<double> g(static_cast<size_t>(m) * m, 0.0);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const double x = cost[node[i] * n + node[j]];
      g[static_cast<size_t>(i) * m + j] = i == j ? 0.0 : (std::isfinite(x) ? x : big);
    }
  }
  const std::vector<int> tour = Solve(g, m, true, o.global_iterations, o);
  std::vector<int> out;
  for (size_t i = 1; i < tour.size(); ++i) out.push_back(subspaces[tour[i] - 1]);
  return out;
}

namespace {

// The cost matrix of SequenceBySubspace with unreachable pairs at LargeCost.
class FiniteCost {
 public:
  FiniteCost(const std::vector<double>& cost, size_t n)
      : cost_(cost), n_(n), big_(LargeCost(cost)) {}
  double operator()(size_t a, size_t b) const {
    const double x = cost_[a * n_ + b];
    return std::isfinite(x) ? x : big_;
  }

 private:
  const std::vector<double>& cost_;
  size_t n_;
  double big_;
};

// Per sub-space: its viewpoints in index order. @throws std::invalid_argument for a
// viewpoint whose sub-space is out of range.
std::vector<std::vector<int>> MembersOf(const std::vector<int>& subspace_of, int n_subspaces) {
  std::vector<std::vector<int>> members(n_subspaces);
  for (int v = 0; v < static_cast<int>(subspace_of.size()); ++v) {
    if (subspace_of[v] < 0 || subspace_of[v] >= n_subspaces) {
      throw std::invalid_argument(
          fmt::format("subspace_of[{}]: {} is not in 0..{}", v, subspace_of[v], n_subspaces - 1));
    }
    members[subspace_of[v]].push_back(v);
  }
  return members;
}

// Global order: an open path from the start over the used sub-spaces' centres, on the rows
// and columns of `cost` (side n) for the start and the centres.
std::vector<int> CentreOrder(const std::vector<double>& cost, size_t n, int nv,
                             const std::vector<std::vector<int>>& members,
                             const SubspaceTourOptions& o) {
  const int n_subspaces = static_cast<int>(members.size());
  auto centre_node = [&](int k) { return static_cast<size_t>(1 + nv + k); };
  std::vector<int> used;
  for (int k = 0; k < n_subspaces; ++k) {
    if (!members[k].empty()) used.push_back(k);
  }
  const size_t nk = static_cast<size_t>(n_subspaces) + 1;
  std::vector<double> g(nk * nk, 0.0);
  for (size_t i = 0; i < nk; ++i) {
    for (size_t j = 0; j < nk; ++j) {
      g[i * nk + j] = cost[(i == 0 ? 0 : centre_node(static_cast<int>(i) - 1)) * n +
                           (j == 0 ? 0 : centre_node(static_cast<int>(j) - 1))];
    }
  }
  return OrderSubspaces(g, n_subspaces, used, o);
}

// The given order restricted to sub-spaces with viewpoints, each once. @throws
// std::invalid_argument for an entry out of range or a sub-space with viewpoints it misses.
std::vector<int> GivenOrder(const std::vector<int>& order,
                            const std::vector<std::vector<int>>& members) {
  const int n_subspaces = static_cast<int>(members.size());
  std::vector<int> out;
  std::vector<char> listed(n_subspaces, 0);
  for (int k : order) {
    if (k < 0 || k >= n_subspaces) {
      throw std::invalid_argument(fmt::format("order: {} is not in 0..{}", k, n_subspaces - 1));
    }
    if (!members[k].empty() && !listed[k]) out.push_back(k);
    listed[k] = 1;
  }
  for (int k = 0; k < n_subspaces; ++k) {
    if (!members[k].empty() && !listed[k]) {
      throw std::invalid_argument(fmt::format("order: misses sub-space {} (it has viewpoints)", k));
    }
  }
  return out;
}

// The viewpoints `mem` of one sub-space in visiting order from node `entry`: an ATSP whose
// arcs back to the entry cost the way to node `next` (toward) or nothing (an open path).
std::vector<int> TourOneSubspace(const FiniteCost& c, const std::vector<int>& mem, size_t entry,
                                 bool toward, size_t next, const SubspaceTourOptions& o) {
  const int m = static_cast<int>(mem.size()) + 1;
  std::vector<size_t> node = {entry};
  for (int v : mem) node.push_back(static_cast<size_t>(v + 1));
  std::vector<double> l(static_cast<size_t>(m) * m, 0.0);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) {
      if (a == b) continue;
      l[static_cast<size_t>(a) * m + b] =
          b == 0 ? (toward ? c(node[a], next) : 0.0) : c(node[a], node[b]);
    }
  }
  const int64_t iters = std::max<int64_t>(o.local_min_iterations, o.local_iterations_per_node * m);
  const std::vector<int> tour = Solve(l, m, false, iters, o);
  std::vector<int> seq;
  for (size_t k = 1; k < tour.size(); ++k) seq.push_back(mem[tour[k] - 1]);
  return seq;
}

}  // namespace

SubspaceTour SequenceBySubspace(const std::vector<double>& cost,
                                const std::vector<int>& subspace_of, int n_subspaces,
                                const SubspaceTourOptions& o, const std::vector<int>& order) {
  const int nv = static_cast<int>(subspace_of.size());
  const size_t n = static_cast<size_t>(1 + nv + n_subspaces);
  if (n_subspaces < 0 || cost.size() != n * n) {
    throw std::invalid_argument(
        fmt::format("cost: {} entries, expected (1 + {} viewpoints + {} sub-spaces)^2", cost.size(),
                    nv, n_subspaces));
  }
  const std::vector<std::vector<int>> members = MembersOf(subspace_of, n_subspaces);
  const FiniteCost c(cost, n);
  SubspaceTour out;
  out.subspaces = order.empty() ? CentreOrder(cost, n, nv, members, o) : GivenOrder(order, members);
  // Each sub-space from the previous exit, ending toward the next centre.
  size_t entry = 0;
  for (size_t i = 0; i < out.subspaces.size(); ++i) {
    const bool toward = o.exit_toward_next && i + 1 < out.subspaces.size();
    const size_t next = toward ? static_cast<size_t>(1 + nv + out.subspaces[i + 1]) : 0;
    std::vector<int> seq = TourOneSubspace(c, members[out.subspaces[i]], entry, toward, next, o);
    entry = static_cast<size_t>(seq.back() + 1);
    out.viewpoints.push_back(std::move(seq));
  }
  return out;
}

}  // namespace asip
