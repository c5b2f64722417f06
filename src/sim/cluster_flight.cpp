// Cluster flight: one timed trajectory through a cluster's viewpoints and on into the next
// cluster, re-planned in motion when the UAV enters the next cluster, when the live map blocks
// the path ahead or when progress stalls; viewpoints are visited in passing.
#include <chrono>

#include "sim/flight.h"

namespace asip {
namespace sim_internal {

namespace {
// A chunk holds at most this many viewpoints (the spline's size stays bounded) [1].
constexpr size_t kMaxChunkViewpoints = 40;
// After a re-plan for a blocked path, the next one waits this long [s].
constexpr double kBlockedReplanGap = 1.0;
// The end of the path counts as reached within this arc length, at rest below this speed.
constexpr double kEndSlack = 0.02;  // [m]
constexpr double kAtRest = 0.1;     // [m/s]
// The yaw command leads the projection by this many physics steps of travel [1].
constexpr double kYawLeadSteps = 1.0;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
// The time law cruises at this fraction of v_max, so that the MPC's solver tolerance keeps the
// flown speed within v_max [-].
constexpr double kCruiseFraction = 0.98;
}  // namespace

// The waypoints still ahead (plan path points and viewpoints, in order) and their trajectory.
struct Flight::Chunk {
  struct Point {
    Vec3 p;
    int viewpoint = -1;  // index of the viewpoint it is, -1 for a plan path point
    double arc = -1.0;   // arc length on the path; -1: not on it
  };
  std::vector<Point> points;
  size_t end = 0;    // viewpoints before this index are in `points` (or done)
  int cluster = -1;  // cluster of the first pending viewpoint when planned
  std::optional<TimedPath> path;
  double blocked_replan_at = -std::numeric_limits<double>::infinity();
  // Progress: the least distance left on the path, when it last fell by progress_step_m, and
  // whether the path was re-planned for a stall since (the time of the last progress stays
  // through re-plans, so that re-plans alone never put off giving up).
  double best = std::numeric_limits<double>::infinity();
  double last_progress = 0.0;
  bool replanned = false;
  int braking_run = 0;    // failed MPC solves in a row
  Vec3 a = Vec3::Zero();  // the acceleration applied until the next control period
};

void Flight::ExtendChunk(const Route& route, size_t end, Chunk* c) const {
  const std::vector<Viewpoint>& vps = route.viewpoints;
  // Through the end of the cluster after the one of the chunk's last viewpoint.
  size_t to = c->end;
  for (int clusters = 0; clusters < 2 && to < end; ++clusters) {
    const int cluster = vps[to].cluster;
    while (to < end && vps[to].cluster == cluster) ++to;
  }
  size_t pending = 0;
  for (const Chunk::Point& q : c->points) pending += q.viewpoint >= 0 ? 1 : 0;
  to = std::min(to, c->end + (kMaxChunkViewpoints > pending ? kMaxChunkViewpoints - pending : 1));
  for (size_t i = c->end; i < to; ++i) {
    const std::vector<Vec3>& leg = route.legs[i];
    for (size_t k = 0; k + 1 < leg.size(); ++k) c->points.push_back({leg[k], -1, -1.0});
    if (!Skipped(i)) c->points.push_back({vps[i].p, static_cast<int>(i), -1.0});
  }
  c->end = std::max(c->end, to);
}

bool Flight::PlanChunk(Chunk* c, bool in_motion) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Viewpoint>& vps = route_->viewpoints;
  std::vector<Vec3> waypoints = {p_};
  std::vector<int> index;  // per waypoint after the first, its entry in c->points
  for (size_t k = 0; k < c->points.size(); ++k) {
    Chunk::Point& q = c->points[k];
    q.arc = -1.0;
    // Plan path corners that the live map shows blocked are left out; viewpoints stay.
    if (q.viewpoint < 0 && field_.Distance(q.p) < o_.uav.radius_m) continue;
    waypoints.push_back(q.p);
    index.push_back(static_cast<int>(k));
  }
  if (waypoints.size() < 2) return false;
  std::vector<int> marked(index.size());
  for (size_t k = 0; k < marked.size(); ++k) marked[k] = static_cast<int>(k + 1);
  const ClusterPath cp = legs_.PlanCluster(waypoints, marked);
  std::vector<YawAnchor> yaws;
  std::vector<SpeedCap> caps;
  const double capture = o_.control.clusters.capture_speed_max_m_s;
  for (size_t k = 0; k < index.size(); ++k) {
    Chunk::Point& q = c->points[index[k]];
    q.arc = cp.viewpoint_arcs[k];
    if (q.viewpoint < 0) continue;
    yaws.push_back({q.arc, vps[q.viewpoint].yaw});
    if (capture > 0) caps.push_back({q.arc, capture});
  }
  TimedPathOptions to;
  to.lateral_accel_m_s2 = o_.control.clusters.lateral_accel_m_s2;
  to.start_yaw_rad = yaw_;
  if (in_motion && cp.points.size() >= 2) {
    const Vec3 dir = (cp.points[1] - cp.points[0]).normalized();
    to.start_speed_m_s = std::max(0.0, v_.dot(dir));
  }
  UavLimits law = o_.uav;
  law.v_max_m_s *= kCruiseFraction;
  c->path.emplace(cp.points, yaws, caps, law, to);
  for (const Chunk::Point& q : c->points) {
    if (q.viewpoint >= 0) {
      c->cluster = vps[q.viewpoint].cluster;
      break;
    }
  }
  ++result_.cluster_plans;
  if (in_motion) {
    result_.replan_times_s.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return true;
}

bool Flight::SkipInside(Chunk* c, size_t next, std::vector<Unreachable>* unreachable,
                        std::vector<Viewpoint>* skipped) {
  bool any = false;
  for (const Chunk::Point& q : c->points) {
    if (q.viewpoint < 0 || static_cast<size_t>(q.viewpoint) == next) continue;
    if (!AnyOccupiedWithin(maps_.hits(), q.p, o_.uav.radius_m)) continue;
    const Viewpoint& vp = route_->viewpoints[q.viewpoint];
    skipped_ids_.insert(vp.id);
    skipped->push_back(vp);
    unreachable->push_back(
        {vp.id, fmt::format("inside an obstacle seen by the sensors (a return within {:g} m)",
                            o_.uav.radius_m)});
    any = true;
  }
  if (any) {
    std::vector<Chunk::Point> kept;
    for (const Chunk::Point& q : c->points) {
      if (q.viewpoint < 0 || !Skipped(q.viewpoint)) kept.push_back(q);
    }
    c->points = std::move(kept);
  }
  return any;
}

bool Flight::PathBlocked(const Chunk& c) const {
  for (const Vec3& q : c.path->PointsAhead(o_.control.clusters.blocked_check_m)) {
    if (field_.Distance(q) < o_.uav.radius_m) return true;
  }
  return false;
}

bool Flight::Visited(const Viewpoint& vp) const {
  const ClusterFlightOptions& k = o_.control.clusters;
  return (p_ - vp.p).norm() <= k.visit_tolerance_m &&
         std::abs(WrapAngle(yaw_ - vp.yaw)) <= k.visit_yaw_tolerance_deg * kDegToRad;
}

size_t Flight::PastDone(size_t next, size_t end, bool past_next) {
  do {
    if (past_next) {
      ++next;
      if (o_.progress) o_.progress(next - progress_first_, progress_total_);
    }
    past_next = true;
  } while (next < end && Skipped(next));
  return next;
}

bool Flight::ReplanChunk(const Route& route, size_t next, size_t end, bool extend, Chunk* c) {
  std::vector<Chunk::Point> ahead;
  for (const Chunk::Point& q : c->points) {
    if (q.viewpoint >= static_cast<int>(next) || (q.viewpoint < 0 && q.arc > c->path->progress()))
      ahead.push_back(q);
  }
  c->points = std::move(ahead);
  if (extend) ExtendChunk(route, end, c);
  if (!PlanChunk(c, true)) return false;
  c->best = c->path->Remaining(p_);
  return true;
}

bool Flight::ClusterControl(Route* route, size_t next, size_t* end, Chunk* c,
                            std::vector<Unreachable>* unreachable) {
  if (AnyOccupiedWithin(maps_.hits(), route->viewpoints[next].p, o_.uav.radius_m)) return false;
  std::vector<Viewpoint> skipped;
  if (SkipInside(c, next, unreachable, &skipped)) {
    size_t added = 0;
    for (const Viewpoint& vp : skipped)
      added += AfterViewpoint(route, vp, false, next, *end + added);
    *end += added;
    if (added > 0) return false;  // the route changed: cluster flight goes on from `next`
    if (!ReplanChunk(*route, next, *end, false, c)) return false;
  }
  c->path->Advance(p_);
  const double remaining = c->path->Remaining(p_);
  if (remaining < c->best - o_.limits.progress_step_m) {
    c->best = remaining;
    c->last_progress = t_;
    c->replanned = false;
  }
  if (t_ - c->last_progress > o_.limits.give_up_after_s) return false;
  const bool stalled = !c->replanned && t_ - c->last_progress > o_.limits.replan_after_s;
  const bool blocked = t_ - c->blocked_replan_at > kBlockedReplanGap && PathBlocked(*c);
  if (stalled || blocked || c->braking_run == kReplanAfterBrakes) {
    ++(blocked ? result_.motion_replans : result_.replans);
    if (blocked) c->blocked_replan_at = t_;
    if (stalled) {
      c->replanned = true;
      mpc_.Reset();
    }
    if (!ReplanChunk(*route, next, *end, false, c)) return false;
  }
  // Past the viewpoint without a visit, or at the path's end without one.
  double arc = -1.0;
  for (const Chunk::Point& q : c->points) {
    if (q.viewpoint == static_cast<int>(next)) arc = q.arc;
  }
  const TimedPath& path = *c->path;
  const bool at_end = path.progress() >= path.length() - kEndSlack && v_.norm() < kAtRest;
  if (arc < 0 || path.progress() > arc + o_.control.clusters.miss_margin_m || at_end) return false;
  c->a = TrackReference(path.Reference(mpc_.options().horizon, mpc_.options().dt,
                                       std::numeric_limits<double>::infinity()),
                        c->last_progress, &c->braking_run);
  return true;
}

void Flight::DropThrough(int visited, Chunk* c) const {
  std::vector<Chunk::Point> rest;
  bool after = false;
  for (const Chunk::Point& q : c->points) {
    if (after) rest.push_back(q);
    after = after || q.viewpoint == visited;
  }
  if (after) c->points = std::move(rest);
}

ClusterExit Flight::FlyClusters(Route* route, size_t next, size_t end,
                                std::vector<Unreachable>* unreachable) {
  const std::vector<Viewpoint>& vps = route->viewpoints;
  route_ = route;
  if (Skipped(next)) next = PastDone(next, end, false);
  if (next >= end || !TimeLimit().empty()) return {next, end, true};
  Chunk c;
  c.end = next;
  c.last_progress = t_;
  ExtendChunk(*route, end, &c);
  if (!PlanChunk(&c, v_.norm() > kAtRest)) return {next, end, true};
  for (;;) {
    current_ = next;
    if (!TimeLimit().empty()) return {next, end, true};
    if (step_ % ctrl_every_ == 0) {
      const size_t before = end;
      if (!ClusterControl(route, next, &end, &c, unreachable)) return {next, end, end == before};
    }
    if (adapter_ && step_ % view_every_ == 0) {
      const ViewDecision d = adapter_->Update(maps_.obstacles(), maps_.map(), maps_.unexplained(),
                                              CameraPose{p_, yaw_, 0.0}, vps, next);
      if (d.adapted) return {next, end, true};  // the adapted views need a stop-mode leg
    }
    const TimedPath& path = *c.path;
    yaw_goal_ = path.YawAt(path.progress() + kYawLeadSteps * v_.norm() * phys_dt_);
    Step(c.a, yaw_goal_);
    if (!Visited(vps[next])) continue;
    const Viewpoint vp = vps[next];
    result_.run.visits.push_back({vp.id, t_, yaw_});
    const size_t added = AfterViewpoint(route, vp, true, next + 1, end);
    end += added;
    const int visited = static_cast<int>(next);
    next = PastDone(next, end, true);
    if (next >= end) return {next, end, true};
    if (added > 0) return {next, end, false};  // the route changed: fly on from `next`
    DropThrough(visited, &c);
    if (vps[next].cluster != c.cluster && !ReplanChunk(*route, next, end, true, &c)) {
      return {next, end, true};
    }
  }
}

}  // namespace sim_internal
}  // namespace asip
