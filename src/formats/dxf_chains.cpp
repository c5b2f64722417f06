// Joining drawn pieces into chains and loops, and classifying them into a scene (see
// dxf_chains.h).
#include "formats/dxf_chains.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "geometry/polygon.h"
#include "geometry/polygon_index.h"
#include "world/solids.h"

namespace asip {
namespace {

constexpr double kMaxStepRad = kPi / 8;

double Round1mm(double v) { return std::round(v * 1000.0) / 1000.0 + 0.0; }

Polyline2 Rounded(const Polyline2& pts, bool closed) {
  Polyline2 out;
  out.reserve(pts.size());
  for (const Vec2& p : pts) out.emplace_back(Round1mm(p.x()), Round1mm(p.y()));
  return DedupPoints(out, closed);
}

// Node index of every end point, end points within tol sharing a node (greedy, grid-hashed).
class EndPointNodes {
 public:
  explicit EndPointNodes(double tol) : tol_(std::max(tol, 1e-9)) {}
  int Find(const Vec2& p) {
    const int64_t cx = static_cast<int64_t>(std::floor(p.x() / tol_));
    const int64_t cy = static_cast<int64_t>(std::floor(p.y() / tol_));
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        auto it = grid_.find({cx + dx, cy + dy});
        if (it == grid_.end()) continue;
        for (int n : it->second) {
          if ((nodes_[n] - p).norm() <= tol_) return n;
        }
      }
    }
    nodes_.push_back(p);
    grid_[{cx, cy}].push_back(static_cast<int>(nodes_.size()) - 1);
    return static_cast<int>(nodes_.size()) - 1;
  }
  const Vec2& At(int n) const { return nodes_[n]; }
  size_t size() const { return nodes_.size(); }

 private:
  double tol_;
  std::vector<Vec2> nodes_;
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> grid_;
};

// Inside or within 1 um of an edge (indexed: boundaries may have many points).
bool NotOutside(const Vec2& p, const PolygonIndex& boundary) {
  return boundary.Contains(p) || boundary.NearEdge(p, 1e-6);
}

// Every vertex and every edge midpoint inside or on the boundary (what ValidateScene asks).
bool Inside(const Polyline2& pts, bool closed, const PolygonIndex& boundary) {
  const auto [lo, hi] = Bounds(boundary.polygon());
  const auto [plo, phi] = Bounds(pts);
  if ((plo.array() < lo.array() - 1e-6).any() || (phi.array() > hi.array() + 1e-6).any()) {
    return false;  // sticks out of the boundary's bounding box
  }
  for (const Vec2& p : pts) {
    if (!NotOutside(p, boundary)) return false;
  }
  const int ne = EdgeCount(pts, closed);
  for (int i = 0; i < ne; ++i) {
    if (!NotOutside(0.5 * (pts[i] + pts[(i + 1) % pts.size()]), boundary)) return false;
  }
  return true;
}

// A point just outside a counter-clockwise boundary and within snap of it, moved 2 mm inside.
Vec2 SnapInside(const Vec2& p, const PolygonIndex& index, double snap) {
  if (NotOutside(p, index)) return p;
  const Polyline2& ccw = index.polygon();
  double best = snap;
  Vec2 out = p;
  // Only edges within snap in y can be within snap (ascending, as a loop over all would go).
  for (const int i : index.EdgesBetween(p.y() - snap, p.y() + snap)) {
    const Vec2& a = ccw[i];
    const Vec2& b = ccw[(i + 1) % ccw.size()];
    const double d = PointSegmentDistance(p, a, b);
    if (d > best) continue;
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = d;
    out = a + t * ab + 0.002 * Perp(ab.normalized());
  }
  return out;
}

}  // namespace

Polyline2 SampleArc(const Vec2& centre, double radius, double a0, double a1, double max_chord_m) {
  const double sweep = a1 - a0;
  const double chord_step = 2.0 * std::asin(std::min(1.0, 0.5 * max_chord_m / radius));
  const double step = std::min(kMaxStepRad, chord_step);
  const int n = std::max(1, static_cast<int>(std::ceil(sweep / step - 1e-9)));
  Polyline2 pts;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + sweep * k / n;
    pts.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return pts;
}

Polyline2 BulgeArc(const Vec2& p, const Vec2& q, double bulge, double max_chord_m) {
  const Vec2 d = q - p;
  const double len = d.norm();
  const double theta = 4.0 * std::atan(bulge);  // included angle, signed
  if (len < 1e-12 || std::abs(theta) < 1e-9) return {q};
  const Vec2 centre = 0.5 * (p + q) + Perp(d / len) * (0.5 * len / std::tan(0.5 * theta));
  const double r = (p - centre).norm();
  const double a0 = std::atan2(p.y() - centre.y(), p.x() - centre.x());
  Polyline2 pts = theta > 0 ? SampleArc(centre, r, a0, a0 + theta, max_chord_m)
                            : SampleArc(centre, r, a0 + theta, a0, max_chord_m);
  if (theta < 0) std::reverse(pts.begin(), pts.end());
  pts.front() = p;
  pts.back() = q;
  pts.erase(pts.begin());
  return pts;
}

std::vector<DrawnPiece> JoinPieces(const std::vector<DrawnPiece>& pieces, double tol_m) {
  std::vector<DrawnPiece> out;
  EndPointNodes nodes(tol_m);
  struct Edge {
    int piece, u, v;
  };
  std::vector<Edge> edges;
  for (size_t i = 0; i < pieces.size(); ++i) {
    const DrawnPiece& p = pieces[i];
    if (p.points.size() < 2) continue;
    if (p.closed) {
      out.push_back(p);
      continue;
    }
    edges.push_back(
        {static_cast<int>(i), nodes.Find(p.points.front()), nodes.Find(p.points.back())});
  }
  std::vector<std::vector<int>> adj(nodes.size());
  for (size_t e = 0; e < edges.size(); ++e) {
    adj[edges[e].u].push_back(static_cast<int>(e));
    adj[edges[e].v].push_back(static_cast<int>(e));
  }
  std::vector<uint8_t> used(edges.size(), 0);
  // Walks from `node` along edge e, through nodes of degree two, into one chain.
  const auto walk = [&](int node, int e) {
    DrawnPiece chain;
    chain.line = pieces[edges[e].piece].line;
    const int first = node;
    chain.points.push_back(nodes.At(node));
    while (e >= 0 && !used[e]) {
      used[e] = 1;
      const Edge& ed = edges[e];
      Polyline2 pts = pieces[ed.piece].points;
      if (ed.u != node) std::reverse(pts.begin(), pts.end());
      node = ed.u == node ? ed.v : ed.u;
      for (size_t k = 1; k + 1 < pts.size(); ++k) chain.points.push_back(pts[k]);
      chain.points.push_back(nodes.At(node));
      int next = -1;
      if (adj[node].size() == 2 && node != first) {
        next = adj[node][0] == e ? adj[node][1] : adj[node][0];
      }
      e = next;
    }
    chain.closed = node == first && chain.points.size() > 3;
    if (chain.closed) chain.points.pop_back();
    out.push_back(std::move(chain));
  };
  for (size_t n = 0; n < adj.size(); ++n) {
    if (adj[n].size() == 2) continue;
    for (int e : adj[n]) {
      if (!used[e]) walk(static_cast<int>(n), e);
    }
  }
  for (size_t e = 0; e < edges.size(); ++e) {  // what is left are pure cycles
    if (!used[e]) walk(edges[e].u, static_cast<int>(e));
  }
  return out;
}

Scene SceneFromChains(const std::vector<DrawnPiece>& joined, const ChainSceneOptions& options,
                      ChainSceneReport* report) {
  ChainSceneReport rep;
  size_t total_points = 0;
  for (const DrawnPiece& p : joined) total_points += p.points.size();
  if (total_points > static_cast<size_t>(options.limits.max_points)) {
    throw std::runtime_error(fmt::format("the drawing has {} points, more than the limit of {}",
                                         total_points, options.limits.max_points));
  }
  std::vector<DrawnPiece> pieces;
  int best = -1, open = 0;
  double best_area = 0.0;
  for (const DrawnPiece& p : joined) {
    DrawnPiece r{Rounded(p.points, p.closed), p.closed, p.line};
    if (r.points.size() < (r.closed ? 3u : 2u)) continue;
    if (r.closed &&
        (std::abs(SignedArea(r.points)) < 1e-9 || FindSelfIntersection(r.points, true))) {
      ++rep.self_crossing;
      continue;
    }
    if (r.closed && std::abs(SignedArea(r.points)) > best_area) {
      best_area = std::abs(SignedArea(r.points));
      best = static_cast<int>(pieces.size());
    }
    open += r.closed ? 0 : 1;
    pieces.push_back(std::move(r));
  }
  if (best < 0) {
    throw std::runtime_error(fmt::format(
        "no closed outline to use as the boundary ({} open chains{})", open,
        rep.self_crossing == 1 ? ", 1 closed outline that crosses itself"
        : rep.self_crossing > 1
            ? fmt::format(", {} closed outlines that cross themselves", rep.self_crossing)
            : std::string()));
  }
  // The extent before the inside tests, which take boundary points x piece points.
  const auto [lo, hi] = Bounds(pieces[best].points);
  const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  if (extent > options.limits.max_extent_m) {
    throw std::runtime_error(
        fmt::format("imported scene: boundary: extent {:.1f} m exceeds the limit of {:.0f} m",
                    extent, options.limits.max_extent_m));
  }
  Scene scene;
  scene.wall_height = options.wall_height;
  scene.boundary = pieces[best].points;
  Polyline2 ccw = scene.boundary;
  if (SignedArea(ccw) < 0) std::reverse(ccw.begin(), ccw.end());
  const PolygonIndex index(ccw);
  for (size_t i = 0; i < pieces.size(); ++i) {
    if (static_cast<int>(i) == best) continue;
    DrawnPiece& p = pieces[i];
    // A piece out of the boundary's box (by more than the snap) stays outside: no point tests.
    const auto [plo, phi] = Bounds(p.points);
    const double margin = std::max(options.snap_m, 0.0) + 1e-6;
    if ((plo.array() < lo.array() - margin).any() || (phi.array() > hi.array() + margin).any()) {
      ++rep.outside;
      continue;
    }
    if (!p.closed) {
      for (Vec2& q : p.points) q = SnapInside(q, index, options.snap_m);
      p.points = Rounded(p.points, false);
      if (p.points.size() < 2) continue;
    }
    if (!Inside(p.points, p.closed, index)) {
      ++rep.outside;
      continue;
    }
    Wall w;
    w.points = p.points;
    w.closed = p.closed;
    w.thickness = options.wall_thickness;
    (p.closed ? rep.footprints : rep.open_walls) += 1;
    scene.walls.push_back(std::move(w));
  }
  if (report) *report = rep;
  return scene;
}

}  // namespace asip
