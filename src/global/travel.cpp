// Collision-free travel lengths and paths (see travel.h).
#include "global/travel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <thread>
#include <type_traits>

#include "geometry/polygon.h"
#include "world/solids.h"

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A pair of the horizontal matrix left for the grid's distance (no corner route) [marker].
constexpr double kNeedsGrid = -1.0;
// The horizontal matrix's rows are shared among at most this many threads by default, each with
// at least this many rows (fewer rows: fewer threads, a small matrix on one).
constexpr int64_t kMaxMatrixWorkers = 8;
constexpr int kRowsPerWorker = 64;

// Calls f(i, worker) for every row i in [0, n) on `workers` threads: worker t takes rows t,
// t + workers, ... (f(i) when it takes the row alone).
template <typename F>
void ForRows(int n, int workers, F&& f) {
  const auto work = [&](int t) {
    for (int i = t; i < n; i += workers) {
      if constexpr (std::is_invocable_v<F, int, int>) {
        f(i, t);
      } else {
        f(i);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
}

FreeGridOptions GridOptions(const TravelOptions& o, double uav_radius_m) {
  FreeGridOptions g;
  g.resolution_m = o.grid_m;
  g.inflation_m = uav_radius_m;
  return g;
}

// Convex corners of the free space: vertices of a solid outline that point into free space,
// and reflex vertices of the boundary. A gentle corner (turn under 30 degrees, as on a
// polygonised circle) gets one node on its bisector at `offset` from both edge lines; a sharp
// one three nodes around it (along both edge normals and the bisector), which keeps paths
// around wall ends close to the true geodesic.
std::vector<Vec2> CornerCandidates(const Solids& solids, double offset) {
  std::vector<Vec2> out;
  auto ring = [&](const Polyline2& poly, bool solid_inside) {
    const size_t n = poly.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& prev = poly[(i + n - 1) % n];
      const Vec2& p = poly[i];
      const Vec2& next = poly[(i + 1) % n];
      const Vec2 e0 = (p - prev).normalized(), e1 = (next - p).normalized();
      const double turn = Cross2(e0, e1);  // > 0: left turn (convex for a CCW polygon)
      // A CCW solid's convex vertices stick into free space; for the CCW boundary, whose
      // inside is free, it is the reflex (right-turn) vertices that do.
      const bool sticks_out = solid_inside ? turn > 1e-9 : turn < -1e-9;
      if (!sticks_out) continue;
      // Perp() of an edge of a CCW polygon points to its inside; the free side is away from
      // a solid's inside and toward the boundary's.
      const double side = solid_inside ? -1.0 : 1.0;
      const Vec2 n0 = side * Perp(e0), n1 = side * Perp(e1);
      const Vec2 bisector = (n0 + n1).normalized();
      const double turn_angle = std::acos(std::clamp(e0.dot(e1), -1.0, 1.0));
      if (turn_angle < DegToRad(30.0)) {
        out.push_back(p + bisector * (offset / std::cos(0.5 * turn_angle)));
      } else {
        // Nodes at offset / cos(22.5 deg) keep the chords between them `offset` out too
        // (exact for a right angle, the common case).
        const double r = offset / std::cos(kPi / 8);
        out.push_back(p + r * n0);
        out.push_back(p + r * bisector);
        out.push_back(p + r * n1);
      }
    }
  };
  ring(solids.boundary(), false);
  for (const SolidOutline& o : solids.outlines()) ring(o.polygon, true);
  return out;
}

}  // namespace

TravelGraph::TravelGraph(const Scene& scene, double uav_radius_m, const TravelOptions& options)
    : options_(options), grid_(scene, GridOptions(options, uav_radius_m)) {
  const Solids solids(scene);
  const double extent = std::max(grid_.nx(), grid_.ny()) * grid_.resolution();
  bounded_ = extent > options.exact_extent_m;
  link_radius_ = bounded_ ? options.link_radius_m : kInf;
  route_radius_ = bounded_ ? options.route_radius_m : kInf;
  pair_radius_ = bounded_ ? options.pair_radius_m : kInf;
  // Corner buckets (also used while merging nearby candidates).
  bucket_m_ = bounded_ ? std::max(1.0, 0.5 * options.link_radius_m) : std::max(1.0, extent);
  bnx_ = std::max(1, static_cast<int>(std::ceil(grid_.nx() * grid_.resolution() / bucket_m_)));
  bny_ = std::max(1, static_cast<int>(std::ceil(grid_.ny() * grid_.resolution() / bucket_m_)));
  buckets_.assign(static_cast<size_t>(bnx_) * bny_, {});
  auto bucket_of = [&](const Vec2& p) {
    const int x =
        std::clamp(static_cast<int>((p.x() - grid_.origin().x()) / bucket_m_), 0, bnx_ - 1);
    const int y =
        std::clamp(static_cast<int>((p.y() - grid_.origin().y()) / bucket_m_), 0, bny_ - 1);
    return y * bnx_ + x;
  };
  // Far enough out that the node's grid cell is free (the grid is conservative by up to a
  // cell's half diagonal).
  const double offset = uav_radius_m + options.margin_m + 0.75 * options.grid_m;
  for (const Vec2& c : CornerCandidates(solids, offset)) {
    if (!grid_.IsFree(c)) continue;
    bool near = false;
    for (int q : NodesNear(c, options.merge_nodes_m)) near = near || q >= 0;
    if (near) continue;
    buckets_[bucket_of(c)].push_back(num_nodes());
    nodes_.push_back(c);
  }
  // Links between mutually visible corners, then Dijkstra from every corner (bounded by
  // route_radius_ in large scenes, and to the nearest settle_max corners in dense ones).
  const int m = num_nodes();
  std::vector<std::vector<std::pair<int, double>>> links(m);
  for (int i = 0; i < m; ++i) {
    for (int j : NodesNear(nodes_[i], link_radius_)) {
      if (j <= i || !grid_.LineOfSight(nodes_[i], nodes_[j])) continue;
      const double d = (nodes_[i] - nodes_[j]).norm();
      links[i].push_back({j, d});
      links[j].push_back({i, d});
    }
  }
  routes_.assign(m, {});
  const int64_t settle_max = std::max<int64_t>(64, options.max_routes / std::max(1, m));
  std::vector<double> dist(m, kInf);
  std::vector<int> pred(m, -1), touched, settled;
  using Item = std::pair<double, int>;
  for (int src = 0; src < m; ++src) {
    std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
    dist[src] = 0.0;
    pred[src] = src;
    touched = {src};
    settled.clear();
    heap.push({0.0, src});
    while (!heap.empty() && static_cast<int64_t>(settled.size()) < settle_max) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[u]) continue;
      settled.push_back(u);  // final: its route (through settled corners only) is the shortest
      for (const auto& [v, w] : links[u]) {
        const double nd = d + w;
        if (nd < dist[v] && nd <= route_radius_) {
          if (dist[v] == kInf) touched.push_back(v);
          dist[v] = nd;
          pred[v] = u;
          heap.push({nd, v});
        }
      }
    }
    std::sort(settled.begin(), settled.end());
    for (int v : settled) routes_[src].push_back({v, dist[v], pred[v]});
    for (int v : touched) {
      dist[v] = kInf;
      pred[v] = -1;
    }
  }
}

std::vector<int> TravelGraph::NodesNear(const Vec2& p, double radius) const {
  std::vector<int> out;
  const double r = std::min(radius, 1e9);
  const int x0 = std::max(0, static_cast<int>((p.x() - r - grid_.origin().x()) / bucket_m_));
  const int x1 = std::min(bnx_ - 1, static_cast<int>((p.x() + r - grid_.origin().x()) / bucket_m_));
  const int y0 = std::max(0, static_cast<int>((p.y() - r - grid_.origin().y()) / bucket_m_));
  const int y1 = std::min(bny_ - 1, static_cast<int>((p.y() + r - grid_.origin().y()) / bucket_m_));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      for (int i : buckets_[y * bnx_ + x]) {
        if ((nodes_[i] - p).norm() <= radius) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool TravelGraph::Visible(const Vec2& a, const Vec2& b) const { return grid_.LineOfSight(a, b); }

std::vector<int> TravelGraph::VisibleNodes(const Vec2& a) const {
  std::vector<int> v;
  for (int i : NodesNear(a, link_radius_)) {
    if (grid_.LineOfSight(a, nodes_[i])) v.push_back(i);
  }
  return v;
}

void TravelGraph::NodeDistancesFrom(const Vec2& a, std::vector<double>* d,
                                    std::vector<int>* first_hop, std::vector<int>* touched) const {
  // d is all-infinite on entry (callers reset the touched entries).
  for (int s : VisibleNodes(a)) {
    const double ds = (nodes_[s] - a).norm();
    for (const Route& r : routes_[s]) {
      const double v = ds + r.dist;
      if (v < (*d)[r.node]) {
        if ((*d)[r.node] == kInf) touched->push_back(r.node);
        (*d)[r.node] = v;
        if (first_hop) (*first_hop)[r.node] = s;
      }
    }
  }
}

std::vector<int> TravelGraph::RouteNodes(int src, int dst) const {
  std::vector<int> back = {dst};
  auto find = [&](int v) {
    const auto& rs = routes_[src];
    auto it = std::lower_bound(rs.begin(), rs.end(), v,
                               [](const Route& r, int key) { return r.node < key; });
    return it != rs.end() && it->node == v ? it->pred : -1;
  };
  for (int v = dst; v != src;) {
    v = find(v);
    if (v < 0) return {};
    back.push_back(v);
  }
  return std::vector<int>(back.rbegin(), back.rend());
}

double TravelGraph::Distance2(const Vec2& a, const Vec2& b) const {
  if (!grid_.IsFree(a) || !grid_.IsFree(b)) return kInf;
  if (Visible(a, b)) return (b - a).norm();
  std::vector<double> da(num_nodes(), kInf);
  std::vector<int> touched;
  NodeDistancesFrom(a, &da, nullptr, &touched);
  const std::vector<int> vb = VisibleNodes(b);
  double best = kInf;
  for (int t : vb) best = std::min(best, da[t] + (nodes_[t] - b).norm());
  if (best < kInf) return best;
  // No corner route: grid distances from the end that sees no corner (as DistanceMatrix).
  return vb.empty() ? GridDistance(b, a) : GridDistance(a, b);
}

std::vector<double> TravelGraph::GridField(const Vec2& from) const {
  const int nx = grid_.nx(), ny = grid_.ny();
  std::vector<double> dist(static_cast<size_t>(nx) * ny, kInf);
  const Cell c0 = grid_.CellOf(from);
  if (!grid_.IsFree(c0)) return dist;
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  const int64_t i0 = static_cast<int64_t>(c0.iy) * nx + c0.ix;
  dist[i0] = (grid_.CentreOf(c0) - from).norm();
  heap.push({dist[i0], i0});
  const double r = grid_.resolution();
  while (!heap.empty()) {
    const auto [d, i] = heap.top();
    heap.pop();
    if (d > dist[i]) continue;
    const int x = static_cast<int>(i % nx), y = static_cast<int>(i / nx);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Cell c{x + dx, y + dy};
        if (!grid_.IsFree(c)) continue;
        // No corner cutting: a diagonal step needs both side cells free.
        if (dx != 0 && dy != 0 &&
            (!grid_.IsFree(Cell{x + dx, y}) || !grid_.IsFree(Cell{x, y + dy}))) {
          continue;
        }
        const int64_t j = static_cast<int64_t>(c.iy) * nx + c.ix;
        const double nd = d + r * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[j]) {
          dist[j] = nd;
          heap.push({nd, j});
        }
      }
    }
  }
  return dist;
}

double TravelGraph::GridDistance(const Vec2& a, const Vec2& b) const {
  if (grid_.ComponentOf(a) < 0 || grid_.ComponentOf(a) != grid_.ComponentOf(b)) return kInf;
  return FieldDistance(GridField(a), b);
}

double TravelGraph::FieldDistance(const std::vector<double>& field, const Vec2& b) const {
  const Cell cb = grid_.CellOf(b);
  if (!grid_.InGrid(cb)) return kInf;
  return field[static_cast<size_t>(cb.iy) * grid_.nx() + cb.ix] + (grid_.CentreOf(cb) - b).norm();
}

double TravelGraph::Distance(const Vec3& a, const Vec3& b) const {
  const double h = Distance2(Xy(a), Xy(b));
  return h == kInf ? kInf : std::hypot(h, b.z() - a.z());
}

std::vector<Vec3> TravelGraph::Path(const Vec3& a, const Vec3& b) const {
  const Vec2 a2 = Xy(a), b2 = Xy(b);
  if (!grid_.IsFree(a2) || !grid_.IsFree(b2)) return {};
  if (Visible(a2, b2)) return {a, b};
  std::vector<double> da(num_nodes(), kInf);
  std::vector<int> hop(num_nodes(), -1), touched;
  NodeDistancesFrom(a2, &da, &hop, &touched);
  double best = kInf;
  int last = -1;
  for (int t : VisibleNodes(b2)) {
    const double v = da[t] + (nodes_[t] - b2).norm();
    if (v < best) {
      best = v;
      last = t;
    }
  }
  Polyline2 pts;
  if (last >= 0) {
    // a -> first corner -> ... -> last corner -> b.
    pts = {a2};
    for (int k : RouteNodes(hop[last], last)) pts.push_back(nodes_[k]);
    pts.push_back(b2);
  } else {
    pts = grid_.ShortestPath(a2, b2);  // no corner route: the grid's own path
    if (pts.empty()) return {};
  }
  double total = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) total += (pts[i] - pts[i - 1]).norm();
  std::vector<Vec3> out;
  double s = 0.0;
  for (size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) s += (pts[i] - pts[i - 1]).norm();
    const double u = total > 0 ? s / total : 1.0;
    out.emplace_back(pts[i].x(), pts[i].y(), a.z() + u * (b.z() - a.z()));
  }
  return out;
}

std::vector<double> TravelGraph::DistanceMatrix(const std::vector<Vec3>& pts) const {
  const int n = static_cast<int>(pts.size());
  // Points sharing a horizontal position (rows of viewpoints stacked in z) share their
  // horizontal travel: it is computed once per ordered pair of distinct positions, from the
  // position of the point of lower index (as for the points one by one).
  std::vector<int> uid(n);
  std::vector<Vec2> uxy;
  std::map<std::pair<double, double>, int> index;
  for (int i = 0; i < n; ++i) {
    const auto [it, added] =
        index.emplace(std::pair{pts[i].x(), pts[i].y()}, static_cast<int>(uxy.size()));
    if (added) uxy.push_back(Xy(pts[i]));
    uid[i] = it->second;
  }
  const int u = static_cast<int>(uxy.size());
  std::vector<char> need(static_cast<size_t>(u) * u, 0);
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) need[static_cast<size_t>(uid[i]) * u + uid[j]] = 1;
  }
  const std::vector<double> h = HorizontalMatrix(uxy, need);
  // Each pair once, from the lower index's side (row i, j > i), then mirrored: the lower
  // triangle is copied tile by tile, so that both the reads and the writes stay in cache.
  std::vector<double> out(static_cast<size_t>(n) * n, 0.0);
  const int workers = MatrixWorkers(n);
  ForRows(n, workers, [&](int i) {
    const double* hi = &h[static_cast<size_t>(uid[i]) * u];
    double* row = &out[static_cast<size_t>(i) * n];
    for (int j = i + 1; j < n; ++j) {
      const double hij = hi[uid[j]];
      row[j] = hij == kInf ? kInf : std::hypot(hij, pts[j].z() - pts[i].z());
    }
  });
  constexpr int kTile = 64;
  ForRows((n + kTile - 1) / kTile, workers, [&](int tile_row) {
    const int i0 = tile_row * kTile, i1 = std::min(n, i0 + kTile);
    for (int j0 = 0; j0 < i1; j0 += kTile) {
      for (int i = i0; i < i1; ++i) {
        for (int j = j0; j < std::min(i, j0 + kTile); ++j)
          out[static_cast<size_t>(i) * n + j] = out[static_cast<size_t>(j) * n + i];
      }
    }
  });
  return out;
}

int TravelGraph::MatrixWorkers(int rows) const {
  const int64_t threads = std::max<int64_t>(
      1, options_.threads > 0
             ? options_.threads
             : std::min<int64_t>(std::thread::hardware_concurrency(), kMaxMatrixWorkers));
  return static_cast<int>(std::clamp<int64_t>(std::max(1, rows / kRowsPerWorker), 1, threads));
}

std::vector<double> TravelGraph::HorizontalMatrix(const std::vector<Vec2>& pts,
                                                  const std::vector<char>& need) const {
  const int n = static_cast<int>(pts.size());
  MatrixRows rows{pts, need, std::vector<std::vector<int>>(n), std::vector<char>(n)};
  for (int i = 0; i < n; ++i) {
    rows.free[i] = grid_.IsFree(pts[i]);
    if (rows.free[i]) rows.vis[i] = VisibleNodes(pts[i]);
  }
  std::vector<double> out(static_cast<size_t>(n) * n, kInf);
  // The rows are independent; each thread has buffers of its own.
  const int workers = MatrixWorkers(n);
  std::vector<std::vector<double>> di(workers, std::vector<double>(num_nodes(), kInf));
  std::vector<std::vector<int>> touched(workers);
  ForRows(n, workers, [&](int i, int worker) {
    RowDistances(rows, i, &di[worker], &touched[worker], &out[static_cast<size_t>(i) * n]);
  });
  // Pairs without a corner route take the grid's distance, in row order as one pass would (the
  // fields are capped at max_grid_fields: the order decides which pairs get one).
  std::map<int, std::vector<double>> fields;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double& h = out[static_cast<size_t>(i) * n + j];
      if (h != kNeedsGrid) continue;
      const int src = rows.vis[j].empty() ? j : i, dst = src == i ? j : i;
      auto it = fields.find(src);
      if (it == fields.end() && static_cast<int>(fields.size()) >= options_.max_grid_fields) {
        h = 1.5 * (pts[i] - pts[j]).norm();
        continue;
      }
      if (it == fields.end()) it = fields.emplace(src, GridField(pts[src])).first;
      h = FieldDistance(it->second, pts[dst]);
    }
  }
  return out;
}

void TravelGraph::RowDistances(const MatrixRows& rows, int i, std::vector<double>* di,
                               std::vector<int>* touched, double* row) const {
  const std::vector<Vec2>& pts = rows.pts;
  const int n = static_cast<int>(pts.size());
  const Vec2 a = pts[i];
  bool have_di = false;
  for (int j = 0; j < n; ++j) {
    if (!rows.need[static_cast<size_t>(i) * n + j] || !rows.free[i] || !rows.free[j]) continue;
    const Vec2 b = pts[j];
    const double straight = (b - a).norm();
    if (straight > pair_radius_ || grid_.LineOfSight(a, b)) {
      row[j] = straight;  // beyond pair_radius_ (large scenes): the lower bound
      continue;
    }
    if (!have_di) {  // distances from a to every corner, once per row
      for (int k : *touched) (*di)[k] = kInf;
      touched->clear();
      NodeDistancesFrom(a, di, nullptr, touched);
      have_di = true;
    }
    double h = kInf;
    for (int t : rows.vis[j]) h = std::min(h, (*di)[t] + (nodes_[t] - b).norm());
    if (h == kInf && grid_.ComponentOf(a) >= 0 && grid_.ComponentOf(a) == grid_.ComponentOf(b)) {
      h = kNeedsGrid;
    }
    row[j] = h;
  }
}

}  // namespace asip
