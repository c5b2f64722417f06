// Plan and run checks (see conformity.h).
#include "eval/conformity.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "geometry/polygon.h"
#include "world/solids.h"

namespace asip {
namespace {

// Distance from p to an axis-aligned box (0 inside).
double BoxDistance(const Vec3& p, const Box& b) {
  return (b.min - p).cwiseMax(p - b.max).cwiseMax(Vec3::Zero()).norm();
}

// Clearance of p to the walls (full-height prisms), to the boxes when given, 0 outside the
// height of the walls.
double Clearance(const Solids& solids, const Scene& scene, const std::vector<Box>& boxes,
                 const Vec3& p) {
  double c = solids.InsideSolid(Xy(p)) ? 0.0 : solids.Clearance(Xy(p));
  if (p.z() < 0 || p.z() > scene.wall_height) c = 0.0;
  for (const Box& b : boxes) c = std::min(c, BoxDistance(p, b));
  return c;
}

std::string Pt(const Vec3& p) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z());
}

// The first point of segment a -> b (sampled every step_m, ends included) nearer than radius
// to the walls or boxes, if any.
bool SegmentCollides(const Solids& solids, const Scene& scene, const std::vector<Box>& boxes,
                     const Vec3& a, const Vec3& b, double radius, double step_m, Vec3* at,
                     double* clearance) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
  for (int k = 0; k <= steps; ++k) {
    const Vec3 p = a + (b - a) * (static_cast<double>(k) / steps);
    const double c = Clearance(solids, scene, boxes, p);
    if (c < radius - 1e-9) {
      *at = p;
      *clearance = c;
      return true;
    }
  }
  return false;
}

// Distance from p to segment a -> b and the parameter of the nearest point in [0, 1].
double SegmentDistance(const Vec3& p, const Vec3& a, const Vec3& b, double* t) {
  const Vec3 d = b - a;
  const double l2 = d.squaredNorm();
  *t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (a + *t * d - p).norm();
}

// Segments of a path: n - 1 of them, or one of zero length for a single point.
size_t SegmentCount(const std::vector<Vec3>& path) {
  return path.size() < 2 ? path.size() : path.size() - 1;
}
const Vec3& SegmentEnd(const std::vector<Vec3>& path, size_t i) {
  return path[std::min(i + 1, path.size() - 1)];
}

void CheckViewpointOrder(const std::vector<Vec3>& path, const std::vector<Viewpoint>& vps,
                         double tolerance, std::vector<Violation>* out) {
  size_t seg = 0;  // the path position reached: segment seg at parameter t0
  double t0 = 0.0;
  for (size_t k = 0; k < vps.size(); ++k) {
    bool found = false;
    for (size_t s = seg; s < SegmentCount(path); ++s) {
      double t = 0.0;
      if (SegmentDistance(vps[k].p, path[s], SegmentEnd(path, s), &t) <= tolerance &&
          (s > seg || t >= t0 - 1e-9)) {
        seg = s;
        t0 = t;
        found = true;
        break;
      }
    }
    if (!found) {
      out->push_back({"viewpoint_not_passed",
                      fmt::format("viewpoints[{}] (id {}) at {}: the path does not pass within "
                                  "{:g} m of it after viewpoints[{}]",
                                  k, vps[k].id, Pt(vps[k].p), tolerance, k == 0 ? 0 : k - 1)});
    }
  }
}

}  // namespace

std::vector<Violation> CheckPlan(const Scene& scene, const Plan& plan, const UavLimits& uav,
                                 const ConformityOptions& o) {
  std::vector<Violation> out;
  std::vector<Vec3> path = plan.path;
  if (path.empty()) {
    for (const Viewpoint& v : plan.viewpoints) path.push_back(v.p);
  }
  const Vec3 start = StartOf(scene);
  if (path.empty()) {
    out.push_back({"path_start", "the plan has neither a path nor viewpoints"});
    return out;
  }
  if ((path.front() - start).norm() > o.start_tolerance_m) {
    out.push_back({"path_start", fmt::format("the path starts at {}, {:.2f} m from the scene's "
                                             "start {} (at most {:g} m)",
                                             Pt(path.front()), (path.front() - start).norm(),
                                             Pt(start), o.start_tolerance_m)});
  }
  CheckViewpointOrder(path, plan.viewpoints, o.viewpoint_tolerance_m, &out);
  const Solids solids(scene);
  for (size_t i = 0; i < SegmentCount(path); ++i) {
    const Vec3& b = SegmentEnd(path, i);
    Vec3 at;
    double c = 0.0;
    if (SegmentCollides(solids, scene, {}, path[i], b, uav.radius_m, o.sample_step_m, &at, &c)) {
      out.push_back({"path_collision",
                     fmt::format("path segment {} ({} -> {}): clearance {:.3f} m at {}, below the "
                                 "UAV radius {:g} m",
                                 i, Pt(path[i]), Pt(b), c, Pt(at), uav.radius_m)});
    }
  }
  return out;
}

std::vector<Violation> CheckRun(const Scene& scene, const Run& run, const UavLimits& uav,
                                const ConformityOptions& o) {
  std::vector<Violation> out;
  const std::vector<TrajectorySample>& tr = run.trajectory;
  const Solids solids(scene);
  for (size_t k = 0; k + 1 < tr.size(); ++k) {
    const TrajectorySample &a = tr[k], &b = tr[k + 1];
    const double dt = b.t - a.t;
    if (!(dt > 0)) {
      out.push_back({"time_order", fmt::format("trajectory[{}]: t = {:g} s does not follow "
                                               "t = {:g} s",
                                               k + 1, b.t, a.t)});
      continue;
    }
    const double step = (b.p - a.p).norm();
    if (step > o.step_factor * uav.v_max_m_s * dt) {
      out.push_back({"teleport", fmt::format("trajectory[{}] -> [{}]: {:.3f} m in {:g} s, more "
                                             "than {:g} x v_max x dt = {:.3f} m",
                                             k, k + 1, step, dt, o.step_factor,
                                             o.step_factor * uav.v_max_m_s * dt)});
    }
    Vec3 at;
    double c = 0.0;
    if (SegmentCollides(solids, scene, scene.obstacles, a.p, b.p, uav.radius_m, o.sample_step_m,
                        &at, &c)) {
      out.push_back({"trajectory_collision",
                     fmt::format("trajectory[{}] -> [{}] (t = {:.2f} s): clearance {:.3f} m at "
                                 "{}, below the UAV radius {:g} m",
                                 k, k + 1, a.t, c, Pt(at), uav.radius_m)});
    }
    if (k == 0) continue;
    // Acceleration from the positions: the change of the mean velocity over the two steps.
    const TrajectorySample& z = tr[k - 1];
    const double dt0 = a.t - z.t;
    if (!(dt0 > 0)) continue;
    const Vec3 acc = ((b.p - a.p) / dt - (a.p - z.p) / dt0) / ((dt + dt0) / 2);
    const double worst = acc.cwiseAbs().maxCoeff();  // a_max bounds each axis
    if (worst > o.accel_factor * uav.a_max_m_s2) {
      out.push_back({"acceleration",
                     fmt::format("trajectory[{}] (t = {:.2f} s): {:.2f} m/s^2 on an axis, more "
                                 "than {:g} x a_max = {:g} m/s^2",
                                 k, a.t, worst, o.accel_factor, o.accel_factor * uav.a_max_m_s2)});
    }
  }
  return out;
}

}  // namespace asip
