// Benchmark-scene generation by rejection sampling of component poses (see generator.h).
#include "world/generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "geometry/polygon.h"

namespace asip {
namespace {

// Stream of the obstacle boxes; the wall placements use streams 0, 1, 2, ... (one per restart).
constexpr uint64_t kObstacleStream = 0x6F6273746163ull;
// Stream of the cracks, independent of walls and boxes.
constexpr uint64_t kDefectStream = 0x637261636B73ull;
// Candidate poses tried for one drawn shape before its sizes are drawn again.
constexpr int kPosesPerShape = 40;

// A placed component's solid outline with its bounding box.
struct Placed {
  Polyline2 outline;
  Vec2 lo, hi;
};

double PointPolygonDistance(const Vec2& p, const Polyline2& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, PointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

// True when two solid outlines are at least `gap` apart and neither holds the other.
bool Separated(const Placed& a, const Placed& b, double gap) {
  if (a.lo.x() - gap >= b.hi.x() || b.lo.x() - gap >= a.hi.x() || a.lo.y() - gap >= b.hi.y() ||
      b.lo.y() - gap >= a.hi.y()) {
    return true;
  }
  if (PolylineDistance(a.outline, true, b.outline, true) < gap) return false;
  // Edges are apart, so the outlines are disjoint unless one lies wholly inside the other.
  return !PointInPolygon(a.outline.front(), b.outline) &&
         !PointInPolygon(b.outline.front(), a.outline);
}

// True when the outline lies inside the boundary at least `gap` from it.
bool InsideWithGap(const Polyline2& outline, const Polyline2& boundary, double gap) {
  for (const Vec2& p : outline) {
    if (!PointInPolygon(p, boundary)) return false;
  }
  return PolylineDistance(outline, true, boundary, true) >= gap;
}

double DrawRotation(double step_deg, Rng& rng) {
  if (step_deg <= 0) return rng.Uniform(0.0, 2.0 * kPi);
  const int n = std::max(1, static_cast<int>(std::lround(360.0 / step_deg)));
  return 2.0 * kPi * rng.UniformInt(n) / n;
}

// The kinds of one placement attempt: each kind of the config once, the rest at random, in a
// random order (truncated when the count is below the number of kinds).
std::vector<ComponentKind> DrawKinds(int config, int count, Rng& rng) {
  const std::vector<ComponentKind> kinds = ConfigKinds(config);
  std::vector<ComponentKind> list = kinds;
  while (static_cast<int>(list.size()) < count) {
    list.push_back(kinds[rng.UniformInt(static_cast<int>(kinds.size()))]);
  }
  rng.Shuffle(list);
  list.resize(count);
  return list;
}

// One placement attempt: every component in turn, or nothing when one does not fit.
std::optional<std::vector<Wall>> PlaceComponents(const GeneratorOptions& opts,
                                                 const Polyline2& boundary, const Vec2& start,
                                                 Rng& rng) {
  const auto [blo, bhi] = Bounds(boundary);
  const double gap = opts.min_passage_m;
  std::vector<Placed> placed;
  std::vector<Wall> walls;
  for (ComponentKind kind : DrawKinds(opts.config, ComponentCount(opts.config, opts.scale), rng)) {
    bool done = false;
    ComponentShape shape;
    for (int t = 0; t < opts.max_tries_per_component && !done; ++t) {
      if (t % kPosesPerShape == 0) {
        shape = DrawShape(kind, opts.sizes, opts.thickness_m, opts.max_chord_m, rng);
      }
      const double angle = DrawRotation(opts.rotation_step_deg, rng);
      const Polyline2 turned = Transform(shape.points, angle, Vec2::Zero());
      const Polyline2 turned_outline = SolidOutlineOf(turned, shape.closed, opts.thickness_m);
      const auto [slo, shi] = Bounds(turned_outline);
      // Offsets that keep the outline's bounding box `gap` inside the boundary's.
      const Vec2 omin = blo + Vec2::Constant(gap) - slo;
      const Vec2 omax = bhi - Vec2::Constant(gap) - shi;
      if (omin.x() > omax.x() || omin.y() > omax.y()) continue;
      const Vec2 offset(rng.Uniform(omin.x(), omax.x()), rng.Uniform(omin.y(), omax.y()));
      Wall wall;
      wall.points = RoundMm(Transform(turned, 0.0, offset));
      wall.closed = shape.closed;
      wall.thickness = opts.thickness_m;
      wall.kind = KindName(kind);
      Placed cand;
      cand.outline = SolidOutlineOf(wall.points, wall.closed, wall.thickness);
      std::tie(cand.lo, cand.hi) = Bounds(cand.outline);
      if (!InsideWithGap(cand.outline, boundary, gap)) continue;
      if (PointInPolygon(start, cand.outline) ||
          PointPolygonDistance(start, cand.outline) < opts.start_clearance_m) {
        continue;
      }
      done = std::all_of(placed.begin(), placed.end(),
                         [&](const Placed& p) { return Separated(cand, p, gap); });
      if (done) {
        placed.push_back(std::move(cand));
        walls.push_back(std::move(wall));
      }
    }
    if (!done) return std::nullopt;
  }
  return walls;
}

std::string OutOfRange(const char* name, double value, const char* range) {
  return fmt::format("{}: {} is not in {}", name, value, range);
}

}  // namespace

std::vector<ComponentKind> ConfigKinds(int config) {
  using K = ComponentKind;
  switch (config) {
    case 1:
      return {K::kLine, K::kL};
    case 2:
      return {K::kLine, K::kL, K::kT};
    case 3:
      return {K::kLine, K::kL, K::kT, K::kCross};
    case 4:
      return {K::kLine, K::kArc, K::kCircle};
    case 5:
      return {K::kLine, K::kL, K::kT, K::kCross, K::kArc, K::kCircle};
  }
  throw std::invalid_argument(fmt::format("config: {} is not one of 1..5", config));
}

int ComponentCount(int config, double scale) {
  static constexpr int kBase[] = {10, 12, 15, 12, 15};
  ConfigKinds(config);  // throws for a bad config
  return std::max(1, static_cast<int>(std::lround(kBase[config - 1] * scale)));
}

void CheckGeneratorOptions(const GeneratorOptions& opts) {
  ConfigKinds(opts.config);
  if (!(opts.scale > 0 && opts.scale <= 64)) {
    throw std::invalid_argument(OutOfRange("scale", opts.scale, "(0, 64]"));
  }
  if (opts.obstacles < 0 || opts.obstacles > 1000) {
    throw std::invalid_argument(fmt::format("obstacles: {} is not in 0..1000", opts.obstacles));
  }
  if (opts.defects < 0 || opts.defects > 1000) {
    throw std::invalid_argument(fmt::format("defects: {} is not in 0..1000", opts.defects));
  }
  auto positive = [](const char* name, double v) {
    if (!(v > 0 && std::isfinite(v))) {
      throw std::invalid_argument(fmt::format("{}: {} must be positive", name, v));
    }
  };
  auto non_negative = [](const char* name, double v) {
    if (!(v >= 0 && std::isfinite(v))) {
      throw std::invalid_argument(fmt::format("{}: {} must not be negative", name, v));
    }
  };
  positive("side_m", opts.side_m);
  positive("wall_height_m", opts.wall_height_m);
  positive("thickness_m", opts.thickness_m);
  positive("max_chord_m", opts.max_chord_m);
  non_negative("min_passage_m", opts.min_passage_m);
  non_negative("start_inset_m", opts.start_inset_m);
  non_negative("start_clearance_m", opts.start_clearance_m);
  non_negative("rotation_step_deg", opts.rotation_step_deg);
  non_negative("obstacle.clearance_m", opts.obstacle.clearance_m);
  positive("obstacle.side_m.min", opts.obstacle.side_m.min);
  positive("obstacle.height_m.min", opts.obstacle.height_m.min);
  if (opts.max_tries_per_component < 1 || opts.max_restarts < 1 ||
      opts.obstacle.max_tries_per_box < 1) {
    throw std::invalid_argument(
        "max_tries_per_component, max_restarts, max_tries_per_box: "
        "must be at least 1");
  }
}

Scene GenerateScene(const GeneratorOptions& opts) {
  CheckGeneratorOptions(opts);
  Scene scene;
  scene.wall_height = opts.wall_height_m;
  const double s = RoundMm(opts.side_m * std::sqrt(opts.scale));
  scene.boundary = {{0.0, 0.0}, {s, 0.0}, {s, s}, {0.0, s}};
  scene.start = Vec3(RoundMm(opts.start_inset_m), RoundMm(opts.start_inset_m),
                     RoundMm(std::min(1.0, 0.5 * opts.wall_height_m)));
  scene.has_start = true;
  const Vec2 start = Xy(scene.start);
  for (int r = 0; r < opts.max_restarts; ++r) {
    Rng rng(DeriveSeed(opts.seed, static_cast<uint64_t>(r)));
    if (auto walls = PlaceComponents(opts, scene.boundary, start, rng)) {
      scene.walls = std::move(*walls);
      break;
    }
  }
  if (scene.walls.empty()) {
    throw std::runtime_error(fmt::format(
        "generate: {} components of config {} do not fit a {} m room with {} m passages "
        "after {} placements; use a larger scale or smaller components",
        ComponentCount(opts.config, opts.scale), opts.config, s, opts.min_passage_m,
        opts.max_restarts));
  }
  Rng obstacle_rng(DeriveSeed(opts.seed, kObstacleStream));
  PlaceObstacles(scene, opts.obstacles, opts.obstacle, obstacle_rng);
  if (opts.defects > 0) {
    Rng defect_rng(DeriveSeed(opts.seed, kDefectStream));
    PlaceDefects(scene, opts.defects, opts.defect, defect_rng);
  }
  return scene;
}

}  // namespace asip
