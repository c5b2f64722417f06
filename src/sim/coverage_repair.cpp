#include "sim/coverage_repair.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensing/cell_ray.h"
#include "sim/map_field.h"
#include "world/occluders.h"

namespace asip {

namespace {
// Candidates are scored on at most this many of the lost cells [1].
constexpr size_t kScoredCells = 128;
}  // namespace

nlohmann::ordered_json CoverageRepairOptionsToJson(const CoverageRepairOptions& o) {
  return {{"enabled", o.enabled},         {"max_per_viewpoint", o.max_per_viewpoint},
          {"min_cells", o.min_cells},     {"track_hz", o.track_hz},
          {"search_m", o.search_m},       {"step_m", o.step_m},
          {"clearance_m", o.clearance_m}, {"ray_margin_m", o.ray_margin_m}};
}

void ValidateCoverageRepairOptions(const CoverageRepairOptions& o) {
  if (!(o.track_hz > 0) || !(o.step_m > 0) || !(o.search_m > 0)) {
    throw std::invalid_argument("simulate: repair track_hz, step_m and search_m must be positive");
  }
  if (o.max_per_viewpoint < 0 || o.min_cells < 1 || !(o.clearance_m >= 0) ||
      !(o.ray_margin_m >= 0)) {
    throw std::invalid_argument(
        "simulate: repair max_per_viewpoint, clearance_m and ray_margin_m must not be negative, "
        "min_cells must be positive");
  }
}

CoverageRepair::CoverageRepair(const Scene& reference, const CameraModel& camera,
                               double cell_size_m, const CoverageRepairOptions& options)
    : options_(options),
      surface_(BuildTargetSurface(reference, cell_size_m)),
      walls_(BuildOcclusion(reference, WorldKind::kReference)),
      vis_(surface_, walls_, camera),
      seen_(surface_.cell_count(), 0),
      expected_(surface_.cell_count(), 0) {}

const std::vector<uint32_t>& CoverageRepair::NominalCells(const Viewpoint& vp) const {
  auto it = nominal_.find(vp.id);
  if (it == nominal_.end()) {
    std::vector<uint32_t> cells;
    vis_.SeenCells(CameraPose{vp.p, vp.yaw, vp.pitch}, &cells);
    it = nominal_.emplace(vp.id, std::move(cells)).first;
  }
  return it->second;
}

void CoverageRepair::Expect(const Viewpoint& vp) {
  if (!pending_.emplace(vp.id, vp).second) return;
  for (uint32_t c : NominalCells(vp)) {
    if (expected_[c] < std::numeric_limits<uint16_t>::max()) ++expected_[c];
  }
}

void CoverageRepair::Done(int id) {
  auto it = pending_.find(id);
  if (it == pending_.end()) return;
  for (uint32_t c : NominalCells(it->second)) {
    if (expected_[c] > 0) --expected_[c];
  }
  pending_.erase(it);
}

bool CoverageRepair::RayFree(const VoxelMap& map, const Vec3& p, uint32_t cell) const {
  return CellRayFree(map, surface_, p, cell, options_.ray_margin_m, UnknownAs::kFree);
}

void CoverageRepair::Track(const CameraPose& pose, const VoxelMap& unexplained) {
  std::vector<uint32_t> cells;
  vis_.SeenCells(pose, &cells);
  for (uint32_t c : cells) {
    if (!seen_[c] && RayFree(unexplained, pose.p, c)) seen_[c] = 1;
  }
}

std::vector<uint32_t> CoverageRepair::LostCells(const Viewpoint& vp, const VoxelMap& unexplained,
                                                bool blocked_only) const {
  std::vector<uint32_t> lost;
  for (uint32_t c : NominalCells(vp)) {
    if (seen_[c] || expected_[c] > 0) continue;
    if (blocked_only && RayFree(unexplained, vp.p, c)) continue;
    lost.push_back(c);
  }
  return lost;
}

std::vector<Vec3> CoverageRepair::Candidates(const Viewpoint& vp, const std::vector<uint32_t>& lost,
                                             const LiveView& live) const {
  // The lost cells' centre and mean normal; the candidates lie on a grid in front of them.
  Vec3 q = Vec3::Zero();
  Vec2 n = Vec2::Zero();
  for (uint32_t c : lost) {
    q += surface_.CellCentre(c);
    n += surface_.CellNormal(c);
  }
  q /= static_cast<double>(lost.size());
  n = n.norm() > 0.3 * static_cast<double>(lost.size()) ? n.normalized()
                                                        : surface_.CellNormal(lost.front());
  const Vec2 t(-n.y(), n.x());
  const CameraModel& cam = vis_.camera();
  const double step = options_.step_m, keep = live.uav_radius_m + options_.clearance_m;
  const double d_nominal = n.dot(Xy(vp.p) - Xy(q));
  const double d_hi =
      std::min(cam.range_max_m - step, std::max(d_nominal, 0.0) + options_.search_m);
  const int lateral = static_cast<int>(std::floor(options_.search_m / step + 1e-9));
  const double z_lo = keep, z_hi = live.wall_height_m - keep;
  std::vector<Vec3> out;
  for (double d = cam.range_min_m + step; d <= d_hi + 1e-9; d += step) {
    for (int s = -lateral; s <= lateral; ++s) {
      const Vec2 xy = Xy(q) + n * d + t * (step * s);
      for (double dz : {0.0, -2.0 * step, 2.0 * step}) {
        const Vec3 p(xy.x(), xy.y(), std::clamp(vp.p.z() + dz, z_lo, std::max(z_lo, z_hi)));
        if (live.field->Distance(p) < keep || AnyOccupiedWithin(*live.hits, p, keep)) continue;
        out.push_back(p);
      }
    }
  }
  return out;
}

std::vector<uint32_t> CoverageRepair::Recovered(const CameraPose& pose,
                                                const std::vector<uint32_t>& lost,
                                                const VoxelMap& unexplained) const {
  std::vector<uint32_t> out;
  for (uint32_t c : lost) {
    if (vis_.Sees(pose, c) && RayFree(unexplained, pose.p, c)) out.push_back(c);
  }
  return out;
}

std::vector<CoverageRepair::Scored> CoverageRepair::ScoreCandidates(
    const Viewpoint& vp, const std::vector<uint32_t>& lost, const LiveView& live) const {
  Vec3 centre = Vec3::Zero();
  for (uint32_t c : lost) centre += surface_.CellCentre(c);
  centre /= static_cast<double>(lost.size());
  // At most kScoredCells of the lost cells, evenly spread, score the candidates.
  const size_t stride = (lost.size() + kScoredCells - 1) / kScoredCells;
  std::vector<uint32_t> sample;
  for (size_t k = 0; k < lost.size(); k += stride) sample.push_back(lost[k]);
  const double min_sampled = static_cast<double>(options_.min_cells) / static_cast<double>(stride);
  std::vector<Scored> scored;
  for (const Vec3& p : Candidates(vp, lost, live)) {
    const CameraPose pose{p, std::atan2(centre.y() - p.y(), centre.x() - p.x()), 0.0};
    std::vector<uint32_t> cells = Recovered(pose, sample, *live.unexplained);
    if (static_cast<double>(cells.size()) >= min_sampled)
      scored.push_back({pose, std::move(cells)});
  }
  return scored;
}

std::vector<Replacement> CoverageRepair::Propose(
    const Viewpoint& vp, std::vector<uint32_t> lost, const LiveView& live,
    const std::function<bool(const Vec3&)>& reachable) const {
  std::vector<Replacement> out;
  if (static_cast<int>(lost.size()) < options_.min_cells || options_.max_per_viewpoint == 0) {
    return out;
  }
  std::vector<Scored> scored = ScoreCandidates(vp, lost, live);
  std::vector<uint8_t> open(surface_.cell_count(), 0);
  for (uint32_t c : lost) open[c] = 1;
  // Greedy cover: the candidate that sees the most sampled cells still open, checked on every
  // open cell and for reachability.
  while (static_cast<int>(out.size()) < options_.max_per_viewpoint) {
    int best = -1, best_count = 0;
    for (size_t k = 0; k < scored.size(); ++k) {
      int count = 0;
      for (uint32_t c : scored[k].cells) count += open[c];
      if (count > best_count) {
        best_count = count;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) break;
    Scored& s = scored[best];
    s.cells.clear();  // taken or dropped
    std::vector<uint32_t> still;
    for (uint32_t c : lost) {
      if (open[c]) still.push_back(c);
    }
    const std::vector<uint32_t> cells = Recovered(s.pose, still, *live.unexplained);
    if (static_cast<int>(cells.size()) < options_.min_cells || !reachable(s.pose.p)) continue;
    Replacement r;
    r.viewpoint = vp;
    r.viewpoint.p = s.pose.p;
    r.viewpoint.yaw = s.pose.yaw;
    r.viewpoint.pitch = 0.0;
    for (uint32_t c : cells) {
      open[c] = 0;
      ++r.cells;
      r.area_m2 += surface_.CellArea(c);
    }
    out.push_back(r);
  }
  return out;
}

size_t CheapestInsertion(const Vec3& from, const std::vector<Vec3>& seq, const Vec3& q,
                         const OcclusionIndex& walls) {
  size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k <= seq.size(); ++k) {
    const Vec3& a = k == 0 ? from : seq[k - 1];
    if (walls.WallsBlock(Xy(a), Xy(q))) continue;
    double cost = (q - a).norm();
    if (k < seq.size()) {
      if (walls.WallsBlock(Xy(q), Xy(seq[k]))) continue;
      cost += (seq[k] - q).norm() - (seq[k] - a).norm();
    }
    if (cost < best_cost - 1e-12) {
      best_cost = cost;
      best = k;
    }
  }
  return best;
}

}  // namespace asip
