// The live occupancy map (see voxel_map.h).
#include "sensing/voxel_map.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "world/solids.h"

namespace asip {
namespace {

constexpr uint8_t kObserved = VoxelMap::kObserved;
constexpr uint8_t kMarkFree = 2;
constexpr uint8_t kMarkOccupied = 4;

void CheckProbability(const char* name, double p) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(fmt::format("voxel map: {} = {} is not in (0, 1)", name, p));
  }
}

// Parameter interval of the segment a + t (b - a), t in [0, 1], inside the box [lo, hi].
bool ClipToBox(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi, double* t0,
               double* t1) {
  double u0 = 0.0, u1 = 1.0;
  const Vec3 d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double s0 = (lo[k] - a[k]) / d[k], s1 = (hi[k] - a[k]) / d[k];
    if (s0 > s1) std::swap(s0, s1);
    u0 = std::max(u0, s0);
    u1 = std::min(u1, s1);
    if (u0 > u1) return false;
  }
  *t0 = u0;
  *t1 = u1;
  return true;
}

}  // namespace

VoxelMapOptions VoxelMapOptionsFromJson(const nlohmann::json& j, const VoxelMapOptions& base) {
  if (!j.is_object()) throw std::runtime_error("voxel map: not an object");
  VoxelMapOptions o = base;
  sensing_internal::ReadJsonNumber(j, "resolution_m", 1e-3, 100.0, &o.resolution_m);
  sensing_internal::ReadJsonNumber(j, "prob_hit", 0.5, 1.0, &o.prob_hit);
  sensing_internal::ReadJsonNumber(j, "prob_miss", 0.0, 0.5, &o.prob_miss);
  sensing_internal::ReadJsonNumber(j, "clamp_min", 0.0, 1.0, &o.clamp_min);
  sensing_internal::ReadJsonNumber(j, "clamp_max", 0.0, 1.0, &o.clamp_max);
  sensing_internal::ReadJsonNumber(j, "occupancy_threshold", 0.0, 1.0, &o.occupancy_threshold);
  sensing_internal::ReadJsonNumber(j, "insert_max_range_m", -1.0, 1e4, &o.insert_max_range_m);
  double max_voxels = static_cast<double>(o.max_voxels);
  sensing_internal::ReadJsonNumber(j, "max_voxels", 1.0, 4e9, &max_voxels);
  o.max_voxels = static_cast<int64_t>(max_voxels);
  return o;
}

nlohmann::json VoxelMapOptionsToJson(const VoxelMapOptions& o) {
  return {{"resolution_m", o.resolution_m},
          {"prob_hit", o.prob_hit},
          {"prob_miss", o.prob_miss},
          {"clamp_min", o.clamp_min},
          {"clamp_max", o.clamp_max},
          {"occupancy_threshold", o.occupancy_threshold},
          {"insert_max_range_m", o.insert_max_range_m},
          {"max_voxels", o.max_voxels}};
}

float LogOdds(double probability) {
  return static_cast<float>(std::log(probability / (1.0 - probability)));
}

VoxelMap::VoxelMap(const Vec3& min_m, const Vec3& max_m, const VoxelMapOptions& options)
    : options_(options) {
  const double res = options_.resolution_m;
  if (!(res > 1e-4 && res < 1e3)) {
    throw std::invalid_argument(
        fmt::format("voxel map: resolution_m = {} is not in (1e-4, 1e3)", res));
  }
  CheckProbability("prob_hit", options_.prob_hit);
  CheckProbability("prob_miss", options_.prob_miss);
  CheckProbability("clamp_min", options_.clamp_min);
  CheckProbability("clamp_max", options_.clamp_max);
  CheckProbability("occupancy_threshold", options_.occupancy_threshold);
  if (!(options_.prob_miss < 0.5 && options_.prob_hit > 0.5 &&
        options_.clamp_min < options_.clamp_max)) {
    throw std::invalid_argument(fmt::format(
        "voxel map: need prob_miss < 0.5 < prob_hit and clamp_min < clamp_max (got {}, {}, {}, {})",
        options_.prob_miss, options_.prob_hit, options_.clamp_min, options_.clamp_max));
  }
  if (!min_m.allFinite() || !max_m.allFinite() || (min_m.array() > max_m.array()).any()) {
    throw std::invalid_argument(fmt::format(
        "voxel map: extent [{}, {}, {}] .. [{}, {}, {}] m is not a finite, non-empty box",
        min_m.x(), min_m.y(), min_m.z(), max_m.x(), max_m.y(), max_m.z()));
  }
  inv_res_ = 1.0 / res;
  const Vec3 cells = (max_m - min_m) * inv_res_ + Vec3::Constant(2.0);
  const double count = cells.x() * cells.y() * cells.z();
  if (count > static_cast<double>(options_.max_voxels) || (cells.array() > 1e9).any() ||
      (min_m.array().abs() > 1e9 * res).any() || (max_m.array().abs() > 1e9 * res).any()) {
    throw std::invalid_argument(fmt::format(
        "voxel map: {:.1f} x {:.1f} x {:.1f} m at {} m needs about {:.0f} voxels, more than "
        "max_voxels = {}",
        max_m.x() - min_m.x(), max_m.y() - min_m.y(), max_m.z() - min_m.z(), res, count,
        options_.max_voxels));
  }
  lo_ = IndexOf(min_m);
  n_ = IndexOf(max_m) - lo_ + Vec3i::Ones();
  l_hit_ = LogOdds(options_.prob_hit);
  l_miss_ = LogOdds(options_.prob_miss);
  l_min_ = LogOdds(options_.clamp_min);
  l_max_ = LogOdds(options_.clamp_max);
  l_occ_ = LogOdds(options_.occupancy_threshold);
  log_odds_.assign(static_cast<size_t>(voxel_count()), 0.0f);
  flags_.assign(static_cast<size_t>(voxel_count()), 0);
}

Vec3i VoxelMap::IndexOf(const Vec3& p) const {
  // Clamped so that far-away points cannot overflow an int; such voxels are outside anyway.
  auto key = [&](double v) {
    return static_cast<int>(std::clamp(std::floor(v * inv_res_), -1e9, 1e9));
  };
  return {key(p.x()), key(p.y()), key(p.z())};
}

Vec3 VoxelMap::CenterOf(const Vec3i& i) const {
  return (i.cast<double>() + Vec3::Constant(0.5)) * options_.resolution_m;
}

float VoxelMap::LogOddsAt(const Vec3i& index) const {
  if (!Contains(index)) return 0.0f;
  const size_t li = Linear(index - lo_);
  return (flags_[li] & kObserved) ? log_odds_[li] : 0.0f;
}

void VoxelMap::SetLogOdds(const Vec3i& index, float log_odds) {
  if (!Contains(index)) return;
  const size_t li = Linear(index - lo_);
  const VoxelState before = StateOfLinear(li);
  log_odds_[li] = std::clamp(log_odds, l_min_, l_max_);
  flags_[li] = kObserved;
  NoteChange(li, before);
}

void VoxelMap::NoteChange(size_t li, VoxelState before) {
  if (StateOfLinear(li) == before) return;
  if (change_log_.size() >= kChangeLogMax) {
    const size_t drop = kChangeLogMax / 2;
    change_log_.erase(change_log_.begin(), change_log_.begin() + drop);
    change_start_ += drop;
  }
  change_log_.push_back(static_cast<uint32_t>(li));  // max_voxels < 2^32
}

bool VoxelMap::ChangesSince(uint64_t from, std::vector<Vec3i>* out) const {
  if (from < change_start_ || from > change_count()) return false;
  const Vec3i& n = n_;
  for (size_t k = from - change_start_; k < change_log_.size(); ++k) {
    const size_t li = change_log_[k];
    const int x = static_cast<int>(li % n.x());
    const int y = static_cast<int>((li / n.x()) % n.y());
    const int z = static_cast<int>(li / (static_cast<size_t>(n.x()) * n.y()));
    out->push_back(lo_ + Vec3i(x, y, z));
  }
  return true;
}

int64_t VoxelMap::CountState(VoxelState state) const {
  int64_t n = 0;
  for (size_t i = 0; i < flags_.size(); ++i) {
    VoxelState s = VoxelState::kUnknown;
    if (flags_[i] & kObserved) {
      s = log_odds_[i] >= l_occ_ ? VoxelState::kOccupied : VoxelState::kFree;
    }
    n += s == state;
  }
  return n;
}

// Amanatides-Woo traversal of the voxels of [a, b] inside the grid, in order, as OctoMap's
// computeRayKeys does it: from a's voxel up to b's voxel, which is visited only when
// include_end (always b's own voxel). The walk takes |di| + |dj| + |dk| steps (one per voxel face
// crossed), so the end voxel is found by counting rather than comparing indices. visit(linear
// index, distance from a where the voxel is entered) returns true to stop.
template <typename Visit>
void VoxelMap::Walk(const Vec3& a, const Vec3& b, bool include_end, Visit&& visit) const {
  if (!a.allFinite() || !b.allFinite()) return;
  const Vec3 seg = b - a;
  Vec3i k = IndexOf(a);
  const Vec3i ke = IndexOf(b);
  if (!Contains(k)) {  // enter the grid where the segment first meets it
    double t0, t1;
    if (!ClipToBox(a, b, min_corner(), max_corner(), &t0, &t1)) return;
    k = IndexOf(a + t0 * seg).cwiseMax(lo_).cwiseMin(lo_ + n_ - Vec3i::Ones());
  }
  const Vec3i c = k - lo_;
  size_t li = Linear(c);
  int64_t steps = (ke - k).cwiseAbs().cast<int64_t>().sum();
  if (steps == 0) {
    if (include_end) visit(li, 0.0);
    return;
  }
  if (visit(li, 0.0)) return;
  const double length = seg.norm(), inv_length = 1.0 / length;
  const double res = options_.resolution_m;
  const double inf = std::numeric_limits<double>::max();
  // Per axis: the distance to the next voxel face, between faces, the linear index step, and
  // the steps left before leaving the grid. Kept in scalars, not arrays indexed by the axis:
  // that keeps the loop in registers, three times faster.
  double t_max[3], t_delta[3];
  int64_t delta[3], room[3];
  const int64_t stride[3] = {1, n_.x(), static_cast<int64_t>(n_.x()) * n_.y()};
  for (int i = 0; i < 3; ++i) {
    const double d = seg[i] * inv_length;
    const int step = d > 0.0 ? 1 : (d < 0.0 ? -1 : 0);
    delta[i] = step * stride[i];
    room[i] = step > 0 ? n_[i] - 1 - c[i] : (step < 0 ? c[i] : 0);
    if (step != 0) {
      t_max[i] = ((k[i] + (step > 0 ? 1 : 0)) * res - a[i]) / d;
      t_delta[i] = res / std::abs(d);
    } else {
      t_max[i] = t_delta[i] = inf;
    }
  }
  double tx = t_max[0], ty = t_max[1], tz = t_max[2];
  const double dx = t_delta[0], dy = t_delta[1], dz = t_delta[2];
  int64_t rx = room[0], ry = room[1], rz = room[2];
  const int64_t lx = delta[0], ly = delta[1], lz = delta[2];
  int64_t l = static_cast<int64_t>(li);
  while (true) {
    // The axis whose voxel face comes first (ties as in OctoMap: z, then y).
    double t_enter;
    if (tx < ty && tx < tz) {
      if (--rx < 0) return;
      l += lx;
      t_enter = tx;
      tx += dx;
    } else if (!(tx < ty) && ty < tz) {
      if (--ry < 0) return;
      l += ly;
      t_enter = ty;
      ty += dy;
    } else {
      if (--rz < 0) return;
      l += lz;
      t_enter = tz;
      tz += dz;
    }
    // The end voxel: reached by count, or (rounding) the voxel whose exit lies beyond b. When
    // b lies on a voxel face the two may differ; include_end then visits b's voxel as well.
    if (--steps == 0 || std::min(std::min(tx, ty), tz) > length) {
      if (!include_end || visit(static_cast<size_t>(l), t_enter) || !Contains(ke)) return;
      const size_t le = Linear(ke - lo_);
      if (le != static_cast<size_t>(l)) visit(le, t_enter);
      return;
    }
    if (visit(static_cast<size_t>(l), t_enter)) return;
  }
}

void VoxelMap::InsertScan(const Scan& scan) { InsertRays(scan.origin, scan.points, scan.hit); }

void VoxelMap::InsertRays(const Vec3& origin, const std::vector<Vec3>& points,
                          const std::vector<uint8_t>& hit) {
  if (points.size() != hit.size()) {
    throw std::invalid_argument(
        fmt::format("voxel map: {} points but {} hit flags", points.size(), hit.size()));
  }
  if (!origin.allFinite()) return;
  const double max_range = options_.insert_max_range_m;
  touched_.clear();
  // Returns first, so that a voxel both passed through and hit in this scan counts as hit.
  for (size_t i = 0; i < points.size(); ++i) {
    if (!hit[i] || !points[i].allFinite()) continue;
    if (max_range > 0.0 && (points[i] - origin).norm() > max_range) continue;
    const Vec3i k = IndexOf(points[i]);
    if (!Contains(k)) continue;
    const size_t li = Linear(k - lo_);
    if (!(flags_[li] & kMarkOccupied)) {
      flags_[li] |= kMarkOccupied;
      touched_.push_back(li);
    }
  }
  auto mark_free = [this](size_t li, double) {
    uint8_t& f = flags_[li];
    if (!(f & (kMarkFree | kMarkOccupied))) {
      f |= kMarkFree;
      touched_.push_back(li);
    }
    return false;
  };
  for (size_t i = 0; i < points.size(); ++i) {
    Vec3 end = points[i];
    if (max_range > 0.0) {
      const double r = (end - origin).norm();
      if (r > max_range) end = origin + (end - origin) * (max_range / r);
    }
    Walk(origin, end, false, mark_free);
  }
  for (size_t li : touched_) {
    const uint8_t f = flags_[li];
    const VoxelState before = StateOfLinear(li);
    const float u = (f & kMarkOccupied) ? l_hit_ : l_miss_;
    const float l = (f & kObserved) ? log_odds_[li] + u : u;
    log_odds_[li] = std::clamp(l, l_min_, l_max_);
    flags_[li] = kObserved;
    NoteChange(li, before);
  }
  touched_.clear();
}

void VoxelMap::SeedFromScene(const Scene& scene) {
  const Solids solids(scene);
  const double res = options_.resolution_m;
  const double touch = res * std::sqrt(0.5);  // a square's circumradius
  for (int y = 0; y < n_.y(); ++y) {
    for (int x = 0; x < n_.x(); ++x) {
      const Vec3 c = CenterOf(lo_ + Vec3i(x, y, 0));
      const Vec2 c2(c.x(), c.y());
      const bool solid = solids.InsideSolid(c2) || solids.Clearance(c2) <= touch;
      for (int z = 0; z < n_.z(); ++z) {
        const double zc = (lo_.z() + z + 0.5) * res;
        if (solid || zc < 0.0 || zc > scene.wall_height) {
          const size_t li = Linear(Vec3i(x, y, z));
          const VoxelState before = StateOfLinear(li);
          log_odds_[li] = l_max_;
          flags_[li] = kObserved;
          NoteChange(li, before);
        }
      }
    }
  }
}

bool VoxelMap::RayFree(const Vec3& a, const Vec3& b, UnknownAs unknown) const {
  const bool unknown_blocks = unknown == UnknownAs::kOccupied;
  if (unknown_blocks && (!Contains(IndexOf(a)) || !Contains(IndexOf(b)))) return false;
  bool free = true;
  Walk(a, b, true, [&](size_t li, double) {
    const uint8_t f = flags_[li];
    const bool blocked = (f & kObserved) ? log_odds_[li] >= l_occ_ : unknown_blocks;
    if (blocked) free = false;
    return blocked;
  });
  return free;
}

std::optional<double> VoxelMap::FirstOccupied(const Vec3& a, const Vec3& b) const {
  std::optional<double> out;
  Walk(a, b, true, [&](size_t li, double t) {
    if ((flags_[li] & kObserved) && log_odds_[li] >= l_occ_) out = t;
    return out.has_value();
  });
  return out;
}

VoxelMap MakeSceneMap(const Scene& scene, const VoxelMapOptions& options, double margin_m) {
  const auto [lo, hi] = SceneBounds(scene);
  const double half = 0.5 * options.resolution_m;
  return VoxelMap(Vec3(lo.x() - margin_m, lo.y() - margin_m, -half),
                  Vec3(hi.x() + margin_m, hi.y() + margin_m, scene.wall_height + half), options);
}

}  // namespace asip
