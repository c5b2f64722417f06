// The frame renderer (see frame_render.h).
#include "imaging/frame_render.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "sensing/camera.h"

namespace asip {
namespace {

uint64_t Mix(uint64_t x) {  // SplitMix64 finaliser
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double LatticeValue(int64_t ix, int64_t iy, uint64_t salt) {
  const uint64_t h =
      Mix(static_cast<uint64_t>(ix) * 0x9E3779B1ull ^ Mix(static_cast<uint64_t>(iy) ^ salt));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// The lattice values of the last cell each texture octave looked up. Neighbouring pixels
// mostly fall into the same cell (the finest default octave is 5 cm, a pixel a few mm), so the
// renderer hashes a cell's corners once instead of at every pixel; the values are the same.
struct LatticeCache {
  struct Cell {
    int64_t ix = 0, iy = 0;
    uint64_t salt = 0;
    bool valid = false;
    double a = 0, b = 0, c = 0, d = 0;  // corners (ix, iy), (ix+1, iy), (ix, iy+1), (ix+1, iy+1)
  };
  Cell octave[8];
};

// floor(x) as an integer, inline (std::floor is a library call without SSE4.1); |x| < 2^62.
int64_t FloorToInt(double x) {
  const int64_t i = static_cast<int64_t>(x);
  return x < static_cast<double>(i) ? i - 1 : i;
}

// Smooth value noise in [0, 1) on the unit lattice; `cell` caches the corner values.
double ValueNoise(double x, double y, uint64_t salt, LatticeCache::Cell* cell) {
  const int64_t ix = FloorToInt(x), iy = FloorToInt(y);
  const double fx = static_cast<double>(ix), fy = static_cast<double>(iy);
  if (!cell->valid || cell->ix != ix || cell->iy != iy || cell->salt != salt) {
    *cell = {ix,
             iy,
             salt,
             true,
             LatticeValue(ix, iy, salt),
             LatticeValue(ix + 1, iy, salt),
             LatticeValue(ix, iy + 1, salt),
             LatticeValue(ix + 1, iy + 1, salt)};
  }
  double u = x - fx, v = y - fy;
  u = u * u * (3 - 2 * u);
  v = v * v * (3 - 2 * v);
  const double a = cell->a, b = cell->b, c = cell->c, d = cell->d;
  return (a + (b - a) * u) + ((c + (d - c) * u) - (a + (b - a) * u)) * v;
}

// Concrete reflectance at surface coordinates (m): fractal value noise around the mean.
double Concrete(const FrameRenderOptions& o, double x, double y, uint64_t salt,
                LatticeCache* cache) {
  double sum = 0.0, amp = 1.0, norm = 0.0, freq = 1.0 / o.texture_scale_m;
  for (int i = 0; i < o.texture_octaves; ++i) {
    sum += amp * (ValueNoise(x * freq, y * freq, salt + i, &cache->octave[i]) - 0.5);
    norm += amp;
    amp *= 0.5;
    freq *= 2.0;
  }
  return std::clamp(o.albedo * (1.0 + 2.0 * o.texture_contrast * sum / norm), 0.0, 1.0);
}

// Distance from p to segment a-b.
double SegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (p - a - s * e).norm();
}

// Share of a pixel of footprint g (m) covered by crack segment s at face point p: the overlap
// of [d - g/2, d + g/2] with the crack's [-w/2, w/2] over g (a box filter across it).
double SegmentCoverage(const CrackSegment& s, const Vec2& p, double g) {
  const double r = s.half_width + 0.5 * g;
  if (p.x() < s.lo.x() - r || p.x() > s.hi.x() + r || p.y() < s.lo.y() - r ||
      p.y() > s.hi.y() + r) {
    return 0.0;
  }
  const double d = SegmentDistance(p, s.a, s.b);
  const double overlap = std::min(d + 0.5 * g, s.half_width) - std::max(d - 0.5 * g, -s.half_width);
  return std::clamp(overlap / g, 0.0, 1.0);
}

// Share of the pixel covered by the face's cracks (the most covering segment). The grid lists
// every segment that can reach p while half the footprint is within its reach; a coarser pixel
// tests them all.
double CrackCoverage(const std::vector<CrackSegment>& segs, const CrackGrid& grid, const Vec2& p,
                     double g) {
  double cov = 0.0;
  if (0.5 * g <= CrackGrid::kReachM) {
    const std::vector<int>* near = grid.Near(p);
    if (near == nullptr) return 0.0;
    for (int i : *near) cov = std::max(cov, SegmentCoverage(segs[i], p, g));
    return cov;
  }
  for (const CrackSegment& s : segs) cov = std::max(cov, SegmentCoverage(s, p, g));
  return cov;
}

// Approximately standard normal noise from a hash: the sum of three uniforms, rescaled.
double HashGaussian(uint64_t h) {
  const double a = static_cast<double>(h & 0x1FFFFF) * 0x1.0p-21;
  const double b = static_cast<double>((h >> 21) & 0x1FFFFF) * 0x1.0p-21;
  const double c = static_cast<double>((h >> 42) & 0x1FFFFF) * 0x1.0p-21;
  return (a + b + c - 1.5) * 2.0;
}

// Light reaching a surface at `range` m with cosine of incidence cos_inc, fraction of full scale.
double Light(const FrameRenderOptions& o, double range, double cos_inc) {
  return o.ambient + o.light_gain * cos_inc * std::pow(o.light_ref_m / std::max(range, 0.05), 2);
}

// Shades one pixel's hit: reflectance, light, cracks; writes R, G, B and returns the share of
// the pixel the face's cracks cover.
double ShadePixel(const RenderWorld& world, const FrameRenderOptions& o, const CameraPose& pose,
                  const Vec3& d, double fx, double exposure, const SurfaceHit& hit, uint64_t noise,
                  LatticeCache* cache, uint8_t* rgb) {
  const Vec3 q = pose.p + hit.t * d;
  const double dn = d.norm();
  const double range = hit.t * dn;
  const double cos_inc = std::abs(hit.normal.dot(d)) / dn;
  double refl = 0.0, coverage = 0.0;
  Vec3 tint(1.0, 0.97, 0.92);
  const int face = FaceOfSurface(hit.surface);
  if (face >= 0) {
    const Face& f = world.faces()[face];
    const Vec2 sz((Xy(q) - f.a).dot((f.b - f.a).normalized()), q.z());
    refl = Concrete(o, sz.x(), sz.y(), 1000 + 16 * face, cache);
    const auto& cracks = world.cracks(face);
    if (!cracks.empty()) {
      coverage = CrackCoverage(cracks, world.crack_grid(face), sz, range / fx);
      refl *= 1.0 - o.crack_darkness * coverage;
    }
  } else if (hit.surface == kSurfaceFloor || hit.surface == kSurfaceCeiling) {
    refl =
        Concrete(o, q.x(), q.y(), hit.surface, cache) * (hit.surface == kSurfaceFloor ? 0.8 : 1.1);
  } else if (hit.surface == kSurfaceObstacle) {
    refl = Concrete(o, q.x() + q.y(), q.z(), 7, cache) * 0.7;
    tint = Vec3(0.75, 0.85, 1.05);
  } else {
    refl = Concrete(o, q.x() + q.y(), q.z(), 11, cache);
  }
  const double grey =
      255.0 * exposure * refl * Light(o, range, cos_inc) + o.noise_std * HashGaussian(noise);
  for (int c = 0; c < 3; ++c) {
    // Rounded to the nearest level (halves up), clamped to [0, 255].
    rgb[c] = static_cast<uint8_t>(std::clamp(grey * tint[c], 0.0, 255.0) + 0.5);
  }
  return coverage;
}

}  // namespace

nlohmann::ordered_json FrameRenderOptionsToJson(const FrameRenderOptions& o) {
  return {{"albedo", o.albedo},
          {"texture_contrast", o.texture_contrast},
          {"texture_scale_m", o.texture_scale_m},
          {"texture_octaves", o.texture_octaves},
          {"ambient", o.ambient},
          {"light_gain", o.light_gain},
          {"light_ref_m", o.light_ref_m},
          {"exposure_level", o.exposure_level},
          {"crack_darkness", o.crack_darkness},
          {"noise_std", o.noise_std},
          {"seed", o.seed}};
}

FrameRenderOptions FrameRenderOptionsFromJson(const nlohmann::json& j,
                                              const FrameRenderOptions& base) {
  using sensing_internal::ReadJsonInt;
  using sensing_internal::ReadJsonNumber;
  FrameRenderOptions o = base;
  ReadJsonNumber(j, "albedo", 1e-3, 1.0, &o.albedo);
  ReadJsonNumber(j, "texture_contrast", 0.0, 0.99, &o.texture_contrast);
  ReadJsonNumber(j, "texture_scale_m", 1e-3, 100.0, &o.texture_scale_m);
  ReadJsonInt(j, "texture_octaves", 1, 8, &o.texture_octaves);
  ReadJsonNumber(j, "ambient", 0.0, 1.0, &o.ambient);
  ReadJsonNumber(j, "light_gain", 0.0, 10.0, &o.light_gain);
  ReadJsonNumber(j, "light_ref_m", 0.01, 100.0, &o.light_ref_m);
  ReadJsonNumber(j, "exposure_level", 1e-3, 1.0, &o.exposure_level);
  ReadJsonNumber(j, "crack_darkness", 1e-3, 1.0, &o.crack_darkness);
  ReadJsonNumber(j, "noise_std", 0.0, 100.0, &o.noise_std);
  if (j.contains("seed")) {
    if (!j.at("seed").is_number_unsigned())
      throw std::runtime_error("seed: not a non-negative integer");
    o.seed = j.at("seed").get<uint64_t>();
  }
  return o;
}

Frame RenderFrame(const RenderWorld& world, const Intrinsics& k, const CameraPose& pose,
                  const FrameRenderOptions& options, int index) {
  Frame fr;
  fr.index = index;
  fr.pose = pose;
  fr.k = k;
  const size_t n = static_cast<size_t>(k.width) * k.height;
  fr.rgb.assign(3 * n, 0);
  fr.depth.assign(n, 0.0f);
  fr.surface.assign(n, kSurfaceNone);
  fr.crack_coverage.assign(n, 0.0f);
  const bool level = std::abs(pose.pitch) < 1e-12;
  const uint64_t stream = Mix(options.seed ^ Mix(static_cast<uint64_t>(index)));
  const Eigen::Matrix3d r = OpticalToWorldRotation(pose);
  ColumnHits col;
  LatticeCache cache;
  // Auto exposure: the centre pixel's surface, of mean albedo, at exposure_level.
  const Vec3 dc = r * Vec3(0.0, 0.0, 1.0);
  world.CastColumn(Xy(pose.p), Xy(dc), &col);
  const SurfaceHit centre = world.Resolve(col, pose.p.z(), dc.z());
  const double exposure =
      options.exposure_level /
      (options.albedo * Light(options, centre.t, std::abs(centre.normal.dot(dc))));
  for (int i = 0; i < k.width; ++i) {
    const double xn = (i + 0.5 - k.cx) / k.fx;
    // Ray directions (xn, yn, 1) in the optical frame: the parameter t is the optical depth.
    // A level camera's column shares one horizontal direction.
    if (level) world.CastColumn(Xy(pose.p), Xy(r * Vec3(xn, 0.0, 1.0)), &col);
    for (int j = 0; j < k.height; ++j) {
      const double yn = (j + 0.5 - k.cy) / k.fy;
      const Vec3 d = r * Vec3(xn, yn, 1.0);
      if (!level) world.CastColumn(Xy(pose.p), Xy(d), &col);
      const SurfaceHit hit = world.Resolve(col, pose.p.z(), d.z());
      const size_t px = static_cast<size_t>(j) * k.width + i;
      if (hit.surface == kSurfaceNone) continue;
      fr.depth[px] = static_cast<float>(hit.t);
      fr.surface[px] = hit.surface;
      fr.crack_coverage[px] = static_cast<float>(ShadePixel(
          world, options, pose, d, k.fx, exposure, hit, Mix(stream ^ px), &cache, &fr.rgb[3 * px]));
    }
  }
  return fr;
}

}  // namespace asip
