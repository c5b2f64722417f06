// Ray casting for the frame renderer (see render_world.h).
#include "imaging/render_world.h"

#include <algorithm>
#include <cmath>

#include "world/defects.h"
#include "world/solids.h"

namespace asip {
namespace {

// Parameter t >= 0 at which o + t d crosses segment a-b, or a negative value.
double CrossSegment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double den = d.x() * e.y() - d.y() * e.x();
  if (std::abs(den) < 1e-15) return -1.0;
  const Vec2 w = a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / den;
  const double s = (w.x() * d.y() - w.y() * d.x()) / den;
  return (s >= 0.0 && s <= 1.0) ? t : -1.0;
}

// The grid over the segments' boxes grown by the reach (empty without segments).
CrackGrid MakeCrackGrid(const std::vector<CrackSegment>& segs) {
  CrackGrid g;
  if (segs.empty()) return g;
  const double reach = CrackGrid::kReachM;
  Vec2 lo = segs[0].lo, hi = segs[0].hi;
  for (const CrackSegment& s : segs) {
    lo = lo.cwiseMin(s.lo - Vec2::Constant(s.half_width));
    hi = hi.cwiseMax(s.hi + Vec2::Constant(s.half_width));
  }
  g.origin = lo - Vec2::Constant(reach);
  g.nx = static_cast<int>((hi.x() + reach - g.origin.x()) / CrackGrid::kCellM) + 1;
  g.ny = static_cast<int>((hi.y() + reach - g.origin.y()) / CrackGrid::kCellM) + 1;
  g.cells.resize(static_cast<size_t>(g.nx) * g.ny);
  for (size_t i = 0; i < segs.size(); ++i) {
    const double grow = segs[i].half_width + reach;
    const Vec2 a = (segs[i].lo - Vec2::Constant(grow) - g.origin) / CrackGrid::kCellM;
    const Vec2 b = (segs[i].hi + Vec2::Constant(grow) - g.origin) / CrackGrid::kCellM;
    for (int y = std::max(0, static_cast<int>(a.y())); y <= std::min(g.ny - 1, int(b.y())); ++y) {
      for (int x = std::max(0, static_cast<int>(a.x())); x <= std::min(g.nx - 1, int(b.x())); ++x) {
        g.cells[static_cast<size_t>(y) * g.nx + x].push_back(static_cast<int>(i));
      }
    }
  }
  return g;
}

}  // namespace

const std::vector<int>* CrackGrid::Near(const Vec2& p) const {
  if (cells.empty()) return nullptr;
  const double x = (p.x() - origin.x()) / kCellM, y = (p.y() - origin.y()) / kCellM;
  if (!(x >= 0 && y >= 0 && x < nx && y < ny)) return nullptr;
  return &cells[static_cast<size_t>(y) * nx + static_cast<size_t>(x)];
}

RenderWorld::RenderWorld(const Scene& scene)
    : boxes_(scene.obstacles), wall_height_(scene.wall_height) {
  const Solids solids(scene);
  faces_ = TargetFaces(solids);
  // Every solid edge; target faces are matched to it by their end points.
  auto face_of = [&](const Vec2& a, const Vec2& b) {
    for (size_t f = 0; f < faces_.size(); ++f) {
      if ((faces_[f].a - a).norm() < 1e-12 && (faces_[f].b - b).norm() < 1e-12) {
        return static_cast<int>(f);
      }
    }
    return -1;
  };
  auto add = [&](const Polyline2& poly, double sign) {
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      if ((b - a).norm() < 1e-9) continue;
      edges_.push_back({a, b, sign * Perp((b - a).normalized()), face_of(a, b)});
    }
  };
  add(solids.boundary(), 1.0);
  for (const SolidOutline& o : solids.outlines()) add(o.polygon, -1.0);
  cracks_.resize(faces_.size());
  for (const Crack& c : scene.defects) {
    const int f = CrackFace(faces_, wall_height_, c);
    if (f < 0) continue;
    for (size_t i = 1; i < c.points.size(); ++i) {
      CrackSegment s;
      s.a = FaceCoordinates(faces_[f], c.points[i - 1]);
      s.b = FaceCoordinates(faces_[f], c.points[i]);
      s.half_width = 0.5e-3 * c.width_mm;
      s.lo = s.a.cwiseMin(s.b);
      s.hi = s.a.cwiseMax(s.b);
      cracks_[f].push_back(s);
    }
  }
  for (const auto& segs : cracks_) crack_grids_.push_back(MakeCrackGrid(segs));
}

void RenderWorld::CastColumn(const Vec2& o, const Vec2& d, ColumnHits* out) const {
  out->t_wall = 1e30;
  out->edge = -1;
  out->boxes.clear();
  for (size_t i = 0; i < edges_.size(); ++i) {
    const RenderEdge& e = edges_[i];
    if (e.normal.dot(d) >= 0) continue;  // seen from behind (or edge-on)
    const double t = CrossSegment(o, d, e.a, e.b);
    if (t > 1e-9 && t < out->t_wall) {
      out->t_wall = t;
      out->edge = static_cast<int>(i);
    }
  }
  for (size_t i = 0; i < boxes_.size(); ++i) {
    // Slab test of the footprint.
    double t0 = 0.0, t1 = out->t_wall;
    Vec2 n_in = -d.normalized();
    bool miss = false;
    for (int k = 0; k < 2 && !miss; ++k) {
      const double lo = boxes_[i].min[k], hi = boxes_[i].max[k];
      if (std::abs(d[k]) < 1e-15) {
        miss = o[k] < lo || o[k] > hi;
        continue;
      }
      double a = (lo - o[k]) / d[k], b = (hi - o[k]) / d[k];
      if (a > b) std::swap(a, b);
      if (a > t0) {
        n_in = Vec2::Zero();
        n_in[k] = d[k] > 0 ? -1.0 : 1.0;
      }
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      miss = t0 > t1;
    }
    if (!miss) out->boxes.push_back({t0, t1, static_cast<int>(i), n_in});
  }
}

SurfaceHit RenderWorld::Resolve(const ColumnHits& col, double oz, double dz) const {
  SurfaceHit h;
  h.t = 1e30;
  // Floor and ceiling end every ray that is not level.
  if (dz < -1e-15) {
    h.t = -oz / dz;
    h.surface = kSurfaceFloor;
    h.normal = Vec3(0, 0, 1);
  } else if (dz > 1e-15) {
    h.t = (wall_height_ - oz) / dz;
    h.surface = kSurfaceCeiling;
    h.normal = Vec3(0, 0, -1);
  }
  if (col.edge >= 0 && col.t_wall < h.t) {
    const RenderEdge& e = edges_[col.edge];
    h.t = col.t_wall;
    h.surface = e.face >= 0 ? static_cast<uint16_t>(e.face + 1) : kSurfaceOtherWall;
    h.normal = Vec3(e.normal.x(), e.normal.y(), 0);
    h.edge = col.edge;
  }
  for (const ColumnHits::BoxSpan& s : col.boxes) {
    if (s.t_in >= h.t) continue;
    const Box& b = boxes_[s.box];
    const double z_in = oz + dz * s.t_in;
    double t = -1.0;
    Vec3 n = Vec3::Zero();
    if (z_in >= b.min.z() && z_in <= b.max.z()) {
      t = s.t_in;  // through a side
      n = Vec3(s.normal.x(), s.normal.y(), 0);
    } else if (z_in > b.max.z() && dz < 0) {
      t = (b.max.z() - oz) / dz;
      n = Vec3(0, 0, 1);
    } else if (z_in < b.min.z() && dz > 0) {
      t = (b.min.z() - oz) / dz;
      n = Vec3(0, 0, -1);
    }
    if (t < s.t_in - 1e-12 || t > s.t_out || t >= h.t) continue;
    h.t = t;
    h.surface = kSurfaceObstacle;
    h.normal = n;
    h.edge = -1;
  }
  return h;
}

}  // namespace asip
