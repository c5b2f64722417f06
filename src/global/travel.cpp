// Collision-free travel lengths and paths (see travel.h).
#include "global/travel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "world/solids.h"

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FreeGridOptions GridOptions(const TravelOptions& o) {
  FreeGridOptions g;
  g.resolution_m = o.grid_m;
  g.inflation_m = o.uav_radius_m;
  return g;
}

// Convex corners of the free space: vertices of a solid outline that point into free space,
// and reflex vertices of the boundary; each pushed out along its bisector by `offset`.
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
      // Perp() of an edge of a CCW polygon points to its inside, so the sum of the two points
      // into the inside along the bisector: away from it for a solid, into it for the
      // boundary, whose inside is the free space.
      const Vec2 inward = Perp(e0) + Perp(e1);
      if (inward.norm() < 1e-9) continue;
      const Vec2 out_dir = (solid_inside ? -inward : inward).normalized();
      // Distance to both edge lines equals offset at offset / cos(angle to the edge normal).
      const Vec2 free_normal = solid_inside ? -Perp(e1) : Perp(e1);
      const double c = std::max(0.2, out_dir.dot(free_normal));
      out.push_back(p + out_dir * (offset / c));
    }
  };
  ring(solids.boundary(), false);
  for (const SolidOutline& o : solids.outlines()) ring(o.polygon, true);
  return out;
}

}  // namespace

TravelGraph::TravelGraph(const Scene& scene, const TravelOptions& options)
    : options_(options), grid_(scene, GridOptions(options)) {
  const Solids solids(scene);
  const double offset = options.uav_radius_m + options.margin_m;
  for (const Vec2& c : CornerCandidates(solids, offset)) {
    if (!grid_.IsFree(c)) continue;
    bool near = false;
    for (const Vec2& q : nodes_) near = near || (q - c).norm() < options.merge_nodes_m;
    if (!near) nodes_.push_back(c);
  }
  // All-pairs shortest paths over the corner visibility graph (Floyd-Warshall).
  const int m = num_nodes();
  apsp_.assign(static_cast<size_t>(m) * m, kInf);
  next_.assign(static_cast<size_t>(m) * m, -1);
  for (int i = 0; i < m; ++i) {
    apsp_[i * m + i] = 0.0;
    next_[i * m + i] = i;
    for (int j = i + 1; j < m; ++j) {
      if (!grid_.LineOfSight(nodes_[i], nodes_[j])) continue;
      const double d = (nodes_[i] - nodes_[j]).norm();
      apsp_[i * m + j] = apsp_[j * m + i] = d;
      next_[i * m + j] = j;
      next_[j * m + i] = i;
    }
  }
  for (int k = 0; k < m; ++k) {
    for (int i = 0; i < m; ++i) {
      const double dik = apsp_[i * m + k];
      if (dik == kInf) continue;
      for (int j = 0; j < m; ++j) {
        const double d = dik + apsp_[k * m + j];
        if (d < apsp_[i * m + j]) {
          apsp_[i * m + j] = d;
          next_[i * m + j] = next_[i * m + k];
        }
      }
    }
  }
}

bool TravelGraph::Visible(const Vec2& a, const Vec2& b) const { return grid_.LineOfSight(a, b); }

std::vector<int> TravelGraph::VisibleNodes(const Vec2& a) const {
  std::vector<int> v;
  for (int i = 0; i < num_nodes(); ++i) {
    if (grid_.LineOfSight(a, nodes_[i])) v.push_back(i);
  }
  return v;
}

std::vector<double> TravelGraph::NodeDistancesFrom(const Vec2& a,
                                                   std::vector<int>* first_hop) const {
  const int m = num_nodes();
  std::vector<double> d(m, kInf);
  if (first_hop) first_hop->assign(m, -1);
  for (int s : VisibleNodes(a)) {
    const double ds = (nodes_[s] - a).norm();
    for (int j = 0; j < m; ++j) {
      const double v = ds + apsp_[s * m + j];
      if (v < d[j]) {
        d[j] = v;
        if (first_hop) (*first_hop)[j] = s;
      }
    }
  }
  return d;
}

double TravelGraph::Distance2(const Vec2& a, const Vec2& b) const {
  if (!grid_.IsFree(a) || !grid_.IsFree(b)) return kInf;
  if (Visible(a, b)) return (b - a).norm();
  const std::vector<double> da = NodeDistancesFrom(a, nullptr);
  double best = kInf;
  for (int t : VisibleNodes(b)) best = std::min(best, da[t] + (nodes_[t] - b).norm());
  return best;
}

double TravelGraph::Distance(const Vec3& a, const Vec3& b) const {
  const double h = Distance2(Xy(a), Xy(b));
  return h == kInf ? kInf : std::hypot(h, b.z() - a.z());
}

std::vector<Vec3> TravelGraph::Path(const Vec3& a, const Vec3& b) const {
  const Vec2 a2 = Xy(a), b2 = Xy(b);
  if (!grid_.IsFree(a2) || !grid_.IsFree(b2)) return {};
  if (Visible(a2, b2)) return {a, b};
  std::vector<int> hop;
  const std::vector<double> da = NodeDistancesFrom(a2, &hop);
  double best = kInf;
  int last = -1;
  for (int t : VisibleNodes(b2)) {
    const double v = da[t] + (nodes_[t] - b2).norm();
    if (v < best) {
      best = v;
      last = t;
    }
  }
  if (last < 0) return {};
  // a -> first corner -> ... -> last corner -> b.
  const int m = num_nodes();
  Polyline2 pts = {a2};
  for (int k = hop[last]; k >= 0; k = next_[k * m + last]) {
    pts.push_back(nodes_[k]);
    if (k == last) break;
  }
  pts.push_back(b2);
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
  const int m = num_nodes();
  std::vector<double> out(static_cast<size_t>(n) * n, 0.0);
  std::vector<std::vector<int>> vis(n);
  std::vector<char> free(n);
  for (int i = 0; i < n; ++i) {
    free[i] = grid_.IsFree(Xy(pts[i]));
    if (free[i]) vis[i] = VisibleNodes(Xy(pts[i]));
  }
  std::vector<double> di(m);
  for (int i = 0; i < n; ++i) {
    const Vec2 a = Xy(pts[i]);
    bool have_di = false;
    for (int j = i + 1; j < n; ++j) {
      double h = kInf;
      const Vec2 b = Xy(pts[j]);
      if (free[i] && free[j]) {
        if (grid_.LineOfSight(a, b)) {
          h = (b - a).norm();
        } else {
          if (!have_di) {  // distances from a to every corner, once per row
            std::fill(di.begin(), di.end(), kInf);
            for (int s : vis[i]) {
              const double ds = (nodes_[s] - a).norm();
              for (int k = 0; k < m; ++k) di[k] = std::min(di[k], ds + apsp_[s * m + k]);
            }
            have_di = true;
          }
          for (int t : vis[j]) h = std::min(h, di[t] + (nodes_[t] - b).norm());
        }
      }
      const double d = h == kInf ? kInf : std::hypot(h, pts[j].z() - pts[i].z());
      out[static_cast<size_t>(i) * n + j] = out[static_cast<size_t>(j) * n + i] = d;
    }
  }
  return out;
}

}  // namespace asip
