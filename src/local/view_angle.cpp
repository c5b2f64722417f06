// Adaptive view-angle planner (see view_angle.h).
//
// A candidate angle phi sees a cell at horizontal distance h, bearing b and height offset dz
// from p (pitch 0, pinhole camera) iff |wrap(b - phi)| <= min(hfov / 2, acos(|dz| / (tan(vfov/2)
// h))), apart from range, incidence and occlusion, which do not depend on phi. So every cell in
// range whose ray is free adds its score to an arc of candidates: a difference array over the
// candidate bins makes one decision O(cells in range + candidates) after one raycast per cell.
#include "local/view_angle.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sensing/cell_ray.h"
#include "sensing/visibility.h"

namespace asip {

nlohmann::json ViewAngleOptionsToJson(const ViewAngleOptions& o) {
  return {{"score_initial", o.score_initial},
          {"score_occluded", o.score_occluded},
          {"score_scanned", o.score_scanned},
          {"candidates", o.candidates},
          {"update_hz", o.update_hz},
          {"yaw_rate_max", o.yaw_rate_max},
          {"min_score", o.min_score},
          {"min_gain", o.min_gain},
          {"cell_stride", o.cell_stride},
          {"ray_end_margin_m", o.ray_end_margin_m},
          {"lookahead_viewpoints", o.lookahead_viewpoints},
          {"blocked_fraction", o.blocked_fraction},
          {"scanned_needs_observed", o.scanned_needs_observed}};
}

ViewAnglePlanner::ViewAnglePlanner(const TargetSurface& surface, const OcclusionIndex& reference,
                                   const CameraModel& camera, const ViewAngleOptions& options)
    : surface_(surface),
      reference_(reference),
      camera_(camera),
      frustum_(camera),
      options_(options) {
  if (options.candidates < 4 || options.cell_stride < 1 || !(options.update_hz > 0) ||
      !(options.score_initial >= 0) || !(options.score_occluded >= options.score_initial) ||
      !(options.score_scanned >= 0) || !(options.min_gain >= 1.0) ||
      options.lookahead_viewpoints < 1) {
    throw std::invalid_argument(
        "view angle planner: candidates >= 4, cell_stride >= 1, update_hz > 0, scores "
        "occluded >= initial >= 0, scanned >= 0, min_gain >= 1, lookahead >= 1 are required");
  }
  const int rows = surface.rows();
  sample_of_cell_.assign(surface.cell_count(), -1);
  Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
  for (size_t c = 0; c < surface.columns.size(); ++c) {
    lo = lo.cwiseMin(surface.columns[c].xy);
    hi = hi.cwiseMax(surface.columns[c].xy);
  }
  for (size_t c = 0; c < surface.columns.size(); c += options.cell_stride) {
    for (int r = options.cell_stride / 2; r < rows; r += options.cell_stride) {
      const uint32_t cell = static_cast<uint32_t>(c * rows + r);
      sample_of_cell_[cell] = static_cast<int>(samples_.size());
      samples_.push_back({cell, options.score_initial, false, false});
    }
  }
  if (samples_.empty()) return;
  origin_ = lo;
  nx_ = static_cast<int>(std::floor(hi.x() - lo.x())) + 1;
  ny_ = static_cast<int>(std::floor(hi.y() - lo.y())) + 1;
  buckets_.assign(static_cast<size_t>(nx_) * ny_, {});
  for (uint32_t s = 0; s < samples_.size(); ++s) {
    const Vec2& xy = surface.columns[surface.ColumnOf(samples_[s].cell)].xy;
    const int ix = std::clamp(static_cast<int>(xy.x() - lo.x()), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>(xy.y() - lo.y()), 0, ny_ - 1);
    buckets_[static_cast<size_t>(iy) * nx_ + ix].push_back(s);
  }
}

template <typename Emit>
void ViewAnglePlanner::ForEachInRange(const Vec3& p, Emit&& emit) const {
  if (buckets_.empty()) return;
  const double r = camera_.range_max_m;
  const int x0 = std::max(0, static_cast<int>(std::floor(p.x() - r - origin_.x())));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor(p.x() + r - origin_.x())));
  const int y0 = std::max(0, static_cast<int>(std::floor(p.y() - r - origin_.y())));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor(p.y() + r - origin_.y())));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      for (uint32_t s : buckets_[static_cast<size_t>(iy) * nx_ + ix]) emit(s);
    }
  }
}

// The ray from p toward the cell, stopped ray_end_margin_m in front of the face's plane (the
// face's own wall voxels would block it otherwise), crosses no occupied voxel.
bool ViewAnglePlanner::RayFree(const VoxelMap& map, const Vec3& p, size_t sample,
                               UnknownAs unknown) const {
  return CellRayFree(map, surface_, p, samples_[sample].cell, options_.ray_end_margin_m, unknown);
}

void ViewAnglePlanner::Rescore(Sample* s) const {
  s->score = s->scanned    ? options_.score_scanned
             : s->occluded ? options_.score_occluded
                           : options_.score_initial;
}

bool ViewAnglePlanner::MarkBlocked(const VoxelMap& map, int key, const CameraPose& nominal) {
  auto it = nominal_.find(key);
  if (it == nominal_.end()) {
    const VisibilityEvaluator vis(surface_, reference_, camera_);
    std::vector<uint32_t> cells, sampled;
    vis.SeenCells(nominal, &cells);
    for (uint32_t c : cells) {
      if (sample_of_cell_[c] >= 0) sampled.push_back(static_cast<uint32_t>(sample_of_cell_[c]));
    }
    it = nominal_.emplace(key, std::move(sampled)).first;
  }
  const std::vector<uint32_t>& view = it->second;
  std::vector<uint32_t> hidden;
  for (uint32_t s : view) {
    if (!RayFree(map, nominal.p, s, UnknownAs::kFree)) hidden.push_back(s);
  }
  const bool blocked =
      !view.empty() && static_cast<double>(hidden.size()) >=
                           options_.blocked_fraction * static_cast<double>(view.size());
  if (!blocked) return false;
  for (uint32_t s : hidden) {
    samples_[s].occluded = true;
    Rescore(&samples_[s]);
  }
  return true;
}

int ViewAnglePlanner::MarkScanned(const VoxelMap& map, const CameraPose& pose,
                                  const VoxelMap* observed) {
  const VoxelMap& seen_free = observed ? *observed : map;
  int marked = 0;
  ForEachInRange(pose.p, [&](uint32_t s) {
    Sample& smp = samples_[s];
    if (smp.scanned) return;
    if (!InView(frustum_, pose, surface_.CellCentre(smp.cell), surface_.CellNormal(smp.cell))) {
      return;
    }
    // Scanned only through space the sensors have observed free: an unobserved voxel may hide
    // part of an obstacle the sparse LiDAR has not yet met.
    if (!RayFree(map, pose.p, s, UnknownAs::kFree)) return;
    if (options_.scanned_needs_observed && !RayFree(seen_free, pose.p, s, UnknownAs::kOccupied)) {
      return;
    }
    smp.scanned = true;
    Rescore(&smp);
    ++marked;
  });
  return marked;
}

void ViewAnglePlanner::CandidateScores(const VoxelMap& map, const Vec3& p, double phi_nominal,
                                       std::vector<double>* total, std::vector<double>* occluded,
                                       int* cells_considered) const {
  const int k = options_.candidates;
  const double bin = 2.0 * kPi / k;
  std::vector<double> dt(static_cast<size_t>(k) + 1, 0.0), doc(static_cast<size_t>(k) + 1, 0.0);
  const double half_h = std::atan(frustum_.tan_h);
  int considered = 0;
  // Adds v to the candidate bins whose angle lies in [a - w, a + w] (wrapping).
  auto add_arc = [&](std::vector<double>& diff, double a, double w, double v) {
    const int lo = static_cast<int>(std::ceil((a - w) / bin));
    const int hi = static_cast<int>(std::floor((a + w) / bin));
    if (hi < lo) return;
    if (hi - lo + 1 >= k) {
      diff[0] += v;
      diff[k] -= v;
      return;
    }
    const int l = ((lo % k) + k) % k, h = ((hi % k) + k) % k;
    if (l <= h) {
      diff[l] += v;
      diff[h + 1] -= v;
    } else {
      diff[l] += v;
      diff[k] -= v;
      diff[0] += v;
      diff[h + 1] -= v;
    }
  };
  ForEachInRange(p, [&](uint32_t s) {
    const Sample& smp = samples_[s];
    if (smp.score <= 0) return;
    const Vec3 q = surface_.CellCentre(smp.cell);
    const Vec3 d = q - p;
    const double dist = d.norm();
    if (dist < frustum_.range_min || dist > frustum_.range_max) return;
    const Vec2& n = surface_.CellNormal(smp.cell);
    if (-(n.x() * d.x() + n.y() * d.y()) / dist < frustum_.cos_max_incidence) return;
    const double h = std::hypot(d.x(), d.y());
    if (h < 1e-9) return;
    const double c = std::abs(d.z()) / (frustum_.tan_v * h);
    if (c > 1.0) return;
    if (!RayFree(map, p, s, UnknownAs::kFree)) return;
    ++considered;
    const double w = std::min(half_h, std::acos(c));
    const double bearing = std::atan2(d.y(), d.x());
    add_arc(dt, bearing, w, smp.score);
    if (smp.occluded && !smp.scanned) add_arc(doc, bearing, w, smp.score);
  });
  total->assign(static_cast<size_t>(k), 0.0);
  occluded->assign(static_cast<size_t>(k), 0.0);
  double run_t = 0.0, run_o = 0.0;
  for (int i = 0; i < k; ++i) {
    run_t += dt[i];
    run_o += doc[i];
    const double weight = (std::cos(i * bin - phi_nominal) + 1.0) / 2.0;
    (*total)[i] = weight * run_t;
    (*occluded)[i] = weight * run_o;
  }
  if (cells_considered) *cells_considered = considered;
}

ViewDecision ViewAnglePlanner::Decide(const VoxelMap& map, const Vec3& p,
                                      double phi_nominal) const {
  std::vector<double> total, occluded;
  ViewDecision d;
  d.yaw = phi_nominal;
  CandidateScores(map, p, phi_nominal, &total, &occluded, &d.cells_considered);
  const int k = options_.candidates;
  const double bin = 2.0 * kPi / k;
  // The weighted argmax among the candidates that see at least min_score of occluded cells
  // (the global argmax may see only ordinary cells while another angle sees the occluded ones).
  int best = -1;
  for (int i = 0; i < k; ++i) {
    if (occluded[i] >= options_.min_score && (best < 0 || total[i] > total[best])) best = i;
  }
  // The nominal angle's own sum (its nearest bin would differ by up to half a bin).
  const int nominal_bin = static_cast<int>(std::lround(WrapAngle(phi_nominal) / bin) + k) % k;
  d.nominal_score = total[nominal_bin];
  d.score = d.nominal_score;
  if (best < 0)
    best = static_cast<int>(std::max_element(total.begin(), total.end()) - total.begin());
  d.occluded_score = occluded[best];
  if (occluded[best] >= options_.min_score && total[best] >= options_.min_gain * d.nominal_score &&
      best != nominal_bin) {
    d.yaw = WrapAngle(best * bin);
    d.adapted = true;
    d.score = total[best];
  }
  return d;
}

int ViewAnglePlanner::OpenOccludedCells(int key) const {
  const auto it = nominal_.find(key);
  if (it == nominal_.end()) return 0;
  int open = 0;
  for (uint32_t s : it->second) open += samples_[s].occluded && !samples_[s].scanned;
  return open;
}

}  // namespace asip
