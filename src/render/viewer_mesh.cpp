// Coverage rectangles of the 3D viewer (see viewer_mesh.h).
#include "render/viewer_mesh.h"

#include <cmath>

namespace asip {
namespace {

// One column's place on its face: the interval [t0, t1] along the face's direction, m.
struct Span {
  int face = 0;
  double t0 = 0.0, t1 = 0.0;
};

Span SpanOf(const TargetSurface& ts, size_t k) {
  const CellColumn& col = ts.columns[k];
  const Face& face = ts.faces[col.face];
  const Vec2 dir = (face.b - face.a).normalized();
  const double t = (col.xy - face.a).dot(dir);
  return {col.face, t - 0.5 * col.width, t + 0.5 * col.width};
}

// Whether column `next` continues `prev` without a gap on the same face.
bool Touches(const Span& prev, const Span& next, double cell_size) {
  return prev.face == next.face && std::abs(next.t0 - prev.t1) <= 1e-6 * cell_size + 1e-9;
}

// A run's colour: a coverage state, and for GsdQuads a band (-1 otherwise).
struct RunKey {
  QuadState state = QuadState::kUnseen;
  int band = -1;
  bool operator==(const RunKey& o) const { return state == o.state && band == o.band; }
};

// The rectangle over [t0, t1] of a face, rows r0 .. r1 - 1, oriented to face its normal.
WallQuad MakeQuad(const TargetSurface& ts, int face_index, double t0, double t1, int r0, int r1,
                  RunKey key, double offset_m) {
  const Face& face = ts.faces[face_index];
  const Vec2 dir = (face.b - face.a).normalized();
  const Vec2 off = face.normal * offset_m;
  Vec2 a = face.a + t0 * dir + off, b = face.a + t1 * dir + off;
  if (Perp(b - a).dot(face.normal) > 0) std::swap(a, b);  // the normal on the right of a -> b
  WallQuad q;
  q.a = a;
  q.b = b;
  q.z0 = ts.row_z[r0] - 0.5 * ts.row_h[r0];
  q.z1 = ts.row_z[r1 - 1] + 0.5 * ts.row_h[r1 - 1];
  q.state = key.state;
  q.band = key.band;
  return q;
}

// A vertical run of rows [r0, r1) of one state, open over [t0, t1] of its face.
struct RowRun {
  int r0 = 0, r1 = 0;
  RunKey state;
  double t0 = 0.0, t1 = 0.0;
};

// Per column, the runs `runs_of` gives; a run equal in rows and state to one of the previous
// touching column is extended, the others are closed into rectangles.
template <typename RunsOf>
std::vector<WallQuad> Merge(const TargetSurface& ts, double offset_m, RunsOf runs_of) {
  std::vector<WallQuad> out;
  std::vector<RowRun> open;
  Span prev;
  int open_face = -1;
  const auto close_all = [&] {
    for (const RowRun& r : open) {
      out.push_back(MakeQuad(ts, open_face, r.t0, r.t1, r.r0, r.r1, r.state, offset_m));
    }
    open.clear();
  };
  for (size_t k = 0; k < ts.columns.size(); ++k) {
    const Span span = SpanOf(ts, k);
    if (open_face >= 0 && !Touches(prev, span, ts.cell_size)) close_all();
    std::vector<RowRun> now = runs_of(k);
    for (RowRun& r : now) {
      r.t0 = span.t0;
      r.t1 = span.t1;
      for (RowRun& o : open) {
        if (o.r0 == r.r0 && o.r1 == r.r1 && o.state == r.state) {
          r.t0 = o.t0;
          o.r1 = -1;  // taken over by r
          break;
        }
      }
    }
    for (const RowRun& o : open) {
      if (o.r1 >= 0)
        out.push_back(MakeQuad(ts, open_face, o.t0, o.t1, o.r0, o.r1, o.state, offset_m));
    }
    open = std::move(now);
    open_face = span.face;
    prev = span;
  }
  close_all();
  return out;
}

// Whether cell i was seen (false when the map holds no seen flags).
bool Seen(const CoverageMap& map, size_t i) { return i < map.seen.size() && map.seen[i] != 0; }

}  // namespace

QuadState StateOfShare(double f) {
  if (f >= 0.999) return QuadState::kSeen;
  if (f <= 0.001) return QuadState::kUnseen;
  return f < 0.5 ? QuadState::kUnderHalf : QuadState::kOverHalf;
}

std::vector<WallQuad> CellQuads(const CoverageMap& map, const WallQuadOptions& options) {
  const TargetSurface& ts = map.surface;
  const int rows = ts.rows();
  if (rows == 0) return {};
  return Merge(ts, options.offset_m, [&](size_t k) {
    std::vector<RowRun> runs;
    for (int r = 0; r < rows; ++r) {
      const QuadState s = options.targets_only      ? QuadState::kTarget
                          : Seen(map, k * rows + r) ? QuadState::kSeen
                                                    : QuadState::kUnseen;
      if (runs.empty() || !(runs.back().state == RunKey{s, -1})) runs.push_back({r, r, {s, -1}});
      runs.back().r1 = r + 1;
    }
    return runs;
  });
}

std::vector<WallQuad> GsdQuads(const CoverageMap& map, double reference_mm,
                               const WallQuadOptions& options) {
  const TargetSurface& ts = map.surface;
  const int rows = ts.rows();
  if (rows == 0 || map.gsd_mm.size() != ts.cell_count()) return {};
  return Merge(ts, options.offset_m, [&](size_t k) {
    std::vector<RowRun> runs;
    for (int r = 0; r < rows; ++r) {
      const GsdBand b = BandOfGsd(map.gsd_mm[k * rows + r], reference_mm);
      const RunKey key{b == GsdBand::kUnseen ? QuadState::kUnseen : QuadState::kSeen,
                       static_cast<int>(b)};
      if (runs.empty() || !(runs.back().state == key)) runs.push_back({r, r, key});
      runs.back().r1 = r + 1;
    }
    return runs;
  });
}

std::vector<WallQuad> ColumnQuads(const CoverageMap& map, const WallQuadOptions& options) {
  const TargetSurface& ts = map.surface;
  const int rows = ts.rows();
  if (rows == 0) return {};
  return Merge(ts, options.offset_m, [&](size_t k) {
    int n = 0;
    for (int r = 0; r < rows; ++r) n += Seen(map, k * rows + r) ? 1 : 0;
    const QuadState s =
        options.targets_only ? QuadState::kTarget : StateOfShare(static_cast<double>(n) / rows);
    return std::vector<RowRun>{{0, rows, {s, -1}}};
  });
}

}  // namespace asip
