// The mission loop: per viewpoint a leg along the plan's path, MPC at the control rate, the
// double integrator and the yaw rate limit at the physics rate, LiDAR scans into the live map.
#include "sim/mission.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "local/bspline_optimizer.h"
#include "sensing/depth_camera.h"
#include "sensing/voxel_map.h"

namespace asip {

namespace {

double BoxClearance(const Vec3& p, const Box& b) {
  const Vec3 d = (b.min - p).cwiseMax(p - b.max);
  const Vec3 outside = d.cwiseMax(0.0);
  const double inside = std::min(0.0, d.maxCoeff());
  return outside.norm() + inside;
}

// Index in plan.path of each viewpoint (searched forward), -1 where it is not a vertex.
std::vector<int> ViewpointVertices(const std::vector<Vec3>& path,
                                   const std::vector<Viewpoint>& vps) {
  std::vector<int> idx(vps.size(), -1);
  size_t from = 0;
  for (size_t i = 0; i < vps.size(); ++i) {
    for (size_t j = from; j < path.size(); ++j) {
      if ((path[j] - vps[i].p).norm() < 1e-3) {
        idx[i] = static_cast<int>(j);
        from = j + 1;
        break;
      }
    }
  }
  return idx;
}

// Direct tracking after this many braking MPC solves in a row, with these gains [1/s^2, 1/s].
constexpr int kTrackAfterBrakes = 10;
constexpr double kTrackKp = 2.0, kTrackKd = 1.5;

int Every(double base_hz, double hz) {
  return std::max(1, static_cast<int>(std::lround(base_hz / hz)));
}

}  // namespace

double TrueClearance(const Scene& truth, const Solids& solids, const Vec3& p) {
  double c = solids.InsideSolid(Xy(p)) ? 0.0 : solids.Clearance(Xy(p));
  if (p.z() < 0 || p.z() > truth.wall_height) c = 0.0;
  for (const Box& b : truth.obstacles) c = std::min(c, BoxClearance(p, b));
  return c;
}

namespace {

// Everything that changes while flying, with the per-step work.
class Flight {
 public:
  Flight(const Scene& truth, const SimOptions& o)
      : truth_(truth),
        o_(o),
        world_(BuildSensorWorld(truth, WorldKind::kTrue)),
        solids_(truth),
        map_(MakeSceneMap(truth, MapOptions(o))),
        obstacles_(MakeSceneMap(truth, MapOptions(o))),
        hits_(MakeSceneMap(truth, MapOptions(o))),
        unexplained_(MakeSceneMap(truth, MapOptions(o))),
        field_(truth, obstacles_, o.field),
        mpc_(MpcOpts(o)),
        rng_(o.noise_seed),
        wall_start_(std::chrono::steady_clock::now()) {
    map_.SeedFromScene(truth);
    obstacles_.SeedFromScene(truth);
    lidar_.horizontal_beams = o.lidar_horizontal_beams;
    lidar_.vertical_beams = o.lidar_vertical_beams;
    lidar_.noise_std_m = o.lidar_noise_std_m;
    phys_dt_ = 1.0 / o.physics_hz;
    ctrl_every_ = Every(o.physics_hz, o.control_hz);
    lidar_every_ = Every(o.physics_hz, o.lidar_hz);
    if (o.depth_hz > 0) {
      depth_ = DepthFromCamera(o.camera, o.depth_width, o.depth_height);
      depth_.noise_std_m = o.lidar_noise_std_m;
      depth_every_ = Every(o.physics_hz, o.depth_hz);
    }
    if (o.down_hz > 0) {
      down_.hfov_deg = down_.vfov_deg = o.down_fov_deg;
      down_.width = down_.height = o.down_rays;
      down_.range_min_m = 0.05;
      down_.range_max_m = o.down_range_m;
      down_.noise_std_m = o.lidar_noise_std_m;
      down_every_ = Every(o.physics_hz, o.down_hz);
    }
    field_every_ = Every(o.physics_hz, o.field_hz);
    record_every_ = Every(o.physics_hz, o.record_hz);
    p_ = StartOf(truth);
    if (EffectiveAdaptation(o) != ViewAdaptation::kNominal) {
      adapter_.emplace(truth, o.camera, o.cell_size_m, o.view);
      view_every_ = Every(o.physics_hz, o.view.planner.update_hz);
    }
    result_.min_clearance_m = std::numeric_limits<double>::infinity();
    Sense();
    if (down_every_ > 0) SenseDown();
    field_.Update(p_);
    Record();
  }

  static VoxelMapOptions MapOptions(const SimOptions& o) {
    VoxelMapOptions m = o.map;
    m.insert_max_range_m = o.lidar_insert_range_m;
    return m;
  }
  static MpcOptions MpcOpts(const SimOptions& o) {
    MpcOptions m = o.mpc;
    m.dt = 1.0 / o.control_hz;
    m.v_max = o.v_max;
    m.a_max = o.a_max;
    m.uav_radius = o.uav_radius_m;
    m.voxel_size = o.map.resolution_m;
    return m;
  }

  // Flies toward viewpoint vps[i] along `leg`; returns "" when reached, else the reason to
  // skip. With view adaptation the yaw follows the view-angle planner, and the viewpoint is
  // done once the planner is back at the nominal yaw (or after max_dwell_s there).
  std::string FlyLeg(const std::vector<Viewpoint>& vps, size_t i, std::vector<Vec3> leg) {
    const Viewpoint& vp = vps[i];
    const std::string reason = FlyTo(vps, i, vp.p, std::move(leg), o_.give_up_after_s);
    if (!reason.empty()) return reason;
    result_.run.visits.push_back({vp.id, t_, yaw_});
    if (adapter_ && EffectiveAdaptation(o_) == ViewAdaptation::kYawAndPosition) {
      // Beyond the paper: step sideways or back, within max_offset_m, to see past the obstacle.
      const std::optional<Vec3> q =
          adapter_->ShiftedPosition(obstacles_, field_, vp, p_, o_.uav_radius_m);
      if (q) {
        ++result_.position_shifts;
        FlyTo(vps, i, *q, {p_, *q}, o_.replan_after_s);  // best effort: no visit, no skip
      }
    }
    return "";
  }

  // Flies to `goal` along `leg` with viewpoint vps[i]'s yaw as the nominal one.
  std::string FlyTo(const std::vector<Viewpoint>& vps, size_t i, const Vec3& goal,
                    std::vector<Vec3> leg, double give_up_after_s) {
    const Viewpoint& vp = vps[i];
    double arrived_at = -1.0;  // when the UAV first came within the tolerance of goal [s]
    yaw_goal_ = vp.yaw;
    view_settled_ = true;
    bool dwell_over = false;        // max_dwell_s spent at the goal: the nominal yaw, then done
    if (t_ >= o_.max_duration_s) {  // before planning a leg that cannot be flown
      result_.timed_out = true;
      return fmt::format("mission time limit of {:g} s reached", o_.max_duration_s);
    }
    PathFollower follow(Guide(leg), o_.follow);
    double best = std::numeric_limits<double>::infinity();
    double last_progress = t_;
    bool replanned = false;
    int braking_run = 0;
    Vec3 a = Vec3::Zero();
    for (;;) {
      if (t_ >= o_.max_duration_s) {
        result_.timed_out = true;
        return fmt::format("mission time limit of {:g} s reached", o_.max_duration_s);
      }
      if (o_.max_wall_time_s > 0 && step_ % 500 == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count() >
              o_.max_wall_time_s) {
        result_.timed_out = true;
        return fmt::format("computation time limit of {:g} s reached", o_.max_wall_time_s);
      }
      if (step_ % ctrl_every_ == 0) {
        if (AnyOccupiedWithin(hits_, goal, o_.uav_radius_m)) {
          return fmt::format("inside an obstacle seen by the sensors (a return within {:g} m)",
                             o_.uav_radius_m);
        }
        follow.Advance(p_);
        const double remaining = follow.Remaining(p_);
        if (remaining < best - o_.progress_step_m) {
          best = remaining;
          last_progress = t_;
          replanned = false;
        }
        if (t_ - last_progress > give_up_after_s) {
          if (arrived_at >= 0) {
            return fmt::format(
                "reached, but position and yaw were not held there together within {:g} s",
                give_up_after_s);
          }
          // Diagnose: a goal never seen free, behind occupied voxels near it, is inside one.
          const bool hidden = map_.State(goal) != VoxelState::kFree &&
                              map_.FirstOccupied(p_, goal).has_value() &&
                              AnyOccupiedWithin(hits_, goal, o_.inside_probe_m);
          // ... and a goal that the live map's grid search cannot reach is closed off.
          const bool closed_off =
              !hidden && BuildGuidePath({p_, goal}, field_, GuideOptions(0.0)).size() < 2;
          return fmt::format("{}no progress for {:g} s",
                             hidden       ? "inside an obstacle seen by the sensors: "
                             : closed_off ? "no path on the live map (obstacles the sensors "
                                            "found close it off): "
                                          : "",
                             give_up_after_s);
        }
        if ((!replanned && t_ - last_progress > o_.replan_after_s) || braking_run == 5) {
          std::vector<Vec3> rest = {p_};
          for (const Vec3& q : follow.PointsAhead()) rest.push_back(q);
          follow = PathFollower(Guide(rest), o_.follow);
          mpc_.Reset();
          replanned = true;
          ++result_.replans;
        }
        follow.set_speed_cap(adapter_ && !view_settled_ ? o_.view.look_speed_m_s
                                                        : std::numeric_limits<double>::infinity());
        const std::vector<MpcState> ref =
            follow.Reference(mpc_.options().horizon, mpc_.options().dt);
        const MpcSolution sol = mpc_.Solve({p_, v_}, ref, field_);
        ++result_.mpc_solves;
        a = sol.a.empty() ? Vec3::Zero() : sol.a.front();
        // A run of failed solves (braking, or kept previous inputs, which run out): re-plan
        // the leg after 5, track directly from 10 on.
        if (sol.status == MpcStatus::kBraking) ++result_.mpc_braking;
        braking_run = sol.status == MpcStatus::kSolved ? 0 : braking_run + 1;
        if (braking_run >= kTrackAfterBrakes) {
          // The MPC has found nothing feasible for a while (a gap narrower than its margins):
          // track the reference directly; the guard below still keeps the radius.
          a = (kTrackKp * (ref[1].p - p_) + kTrackKd * (ref[1].v - v_))
                  .cwiseMax(-o_.a_max)
                  .cwiseMin(o_.a_max);
          ++result_.direct_tracking;
        }
        const bool stuck = t_ - last_progress > o_.replan_after_s + 1.0;
        a = Guard(a, ref[1].v, sol.status == MpcStatus::kBraking || stuck);
      }
      if (adapter_ && dwell_over) {  // the adapted views had their time: back to nominal
        yaw_goal_ = vp.yaw;
        view_settled_ = true;
      } else if (adapter_ && step_ % view_every_ == 0) {
        const ViewDecision d =
            adapter_->Update(obstacles_, map_, unexplained_, CameraPose{p_, yaw_, 0.0}, vps, i);
        yaw_goal_ = d.yaw;
        view_settled_ = !d.adapted;
      } else if (!adapter_) {
        yaw_goal_ = vp.yaw;
      }
      Step(a, yaw_goal_);
      const bool there = (p_ - goal).norm() <= o_.reach_tolerance_m;
      if (there && arrived_at < 0) arrived_at = t_;
      dwell_over = dwell_over || (there && adapter_ && t_ - arrived_at >= o_.view.max_dwell_s);
      if (there && view_settled_ && std::abs(WrapAngle(yaw_ - vp.yaw)) <= o_.yaw_tolerance_rad) {
        return "";
      }
    }
  }

  SimResult Finish() {
    if (step_ % record_every_ != 0) Record();
    if (adapter_) {
      result_.view_decisions = adapter_->decisions();
      result_.view_adapted = adapter_->adapted_decisions();
      result_.view_decision_time_s = adapter_->decision_time_s();
    }
    if (!std::isfinite(result_.min_clearance_m)) result_.min_clearance_m = 0.0;
    result_.sim_time_s = t_;
    return std::move(result_);
  }

  const Vec3& position() const { return p_; }

 private:
  // The guide search and the static planner with the UAV's radius, limits and `margin` [m].
  BsplineOptimizerOptions GuideOptions(double margin) const {
    BsplineOptimizerOptions bo;
    bo.uav_radius = o_.uav_radius_m;
    bo.safety_margin = margin;
    bo.search.z_max = truth_.wall_height - 0.3;
    bo.v_max = o_.v_max;
    bo.a_max = o_.a_max;
    return bo;
  }

  // The collision-free polyline through `waypoints` on the live map, or the waypoints
  // themselves when the grid search finds none (the MPC still keeps clear).
  std::vector<Vec3> Guide(const std::vector<Vec3>& waypoints) {
    if (waypoints.size() < 2) return waypoints;
    BsplineOptimizerOptions bo = GuideOptions(o_.guide_margin_m);
    std::vector<Vec3> guide = BuildGuidePath(waypoints, field_, bo);
    if (guide.size() < 2) {  // in a tight spot: any path that keeps the radius
      bo.safety_margin = 0.0;
      guide = BuildGuidePath(waypoints, field_, bo);
    }
    if (guide.size() < 2) return waypoints;
    if (!o_.static_planner) return guide;
    // The static planner smooths the guide into a B-spline; the MPC tracks its samples. A
    // spline that still collides (kFallback) is not flown: the guide polyline is.
    const StaticPlanResult sp = OptimizeBspline(guide, field_, bo);
    ++result_.static_plans;
    if (sp.status != StaticPlanStatus::kOptimized || !sp.trajectory) {
      ++result_.static_fallbacks;
      return guide;
    }
    std::vector<Vec3> smooth = sp.trajectory->Sample(o_.static_sample_s);
    smooth.front() = guide.front();
    smooth.back() = guide.back();
    return smooth;
  }

  // Safety layer over the MPC. Within the radius plus a voxel of what the map knows (plus
  // another voxel when the MPC found nothing feasible or makes no progress): slide out along the
  // reference direction with its component into the obstacle removed, pushed away along the
  // distance gradient. Otherwise full braking when the next control period's motion would come that
  // close.
  Vec3 Guard(const Vec3& a, const Vec3& ref_velocity, bool mpc_stuck) {
    const double tc = mpc_.options().dt;
    const double keep = o_.uav_radius_m + o_.map.resolution_m;
    Vec3 grad;
    const double d_now = field_.Distance(p_, &grad);
    const double recover_below = mpc_stuck ? keep + o_.map.resolution_m : keep;
    if (d_now < recover_below && grad.norm() > 1e-6) {
      ++result_.guard_brakes;
      const Vec3 g = grad.normalized();
      Vec3 along = ref_velocity;
      if (along.dot(g) < 0) along -= along.dot(g) * g;
      const Vec3 slide = along.norm() > 1e-6 ? Vec3(0.3 * along.normalized()) : Vec3::Zero();
      const Vec3 v_des = slide + 0.2 * g;
      return ((v_des - v_) / tc).cwiseMax(-o_.a_max).cwiseMin(o_.a_max);
    }
    const Vec3 next = p_ + v_ * tc + 0.5 * a * tc * tc;
    // Where the UAV already stands closer than `keep` (a narrow gap), a move that keeps what
    // clearance it has (never below the radius plus 2 cm) is allowed: else it could never leave.
    const double need = std::max(o_.uav_radius_m + 0.02, std::min(keep, d_now - 0.02));
    if (field_.SegmentFree(p_, next, need)) return a;
    ++result_.guard_brakes;
    return BrakingInputs(v_, 1, tc, o_.a_max).front();
  }

  void Step(const Vec3& a, double yaw_goal) {
    p_ += v_ * phys_dt_ + 0.5 * a * phys_dt_ * phys_dt_;
    v_ += a * phys_dt_;
    const double dyaw = WrapAngle(yaw_goal - yaw_);
    const double max_step = o_.yaw_rate_max * phys_dt_;
    yaw_ = WrapAngle(yaw_ + std::clamp(dyaw, -max_step, max_step));
    ++step_;
    t_ = step_ * phys_dt_;
    const double c = TrueClearance(truth_, solids_, p_);
    result_.min_clearance_m = std::min(result_.min_clearance_m, c);
    const bool contact = c < o_.uav_radius_m;
    if (contact && !in_contact_) ++result_.collisions;
    in_contact_ = contact;
    if (step_ % lidar_every_ == 0) Sense();
    if (depth_every_ > 0 && step_ % depth_every_ == 0) SenseDepth();
    if (down_every_ > 0 && step_ % down_every_ == 0) SenseDown();
    if (step_ % field_every_ == 0) field_.Update(p_);
    if (step_ % record_every_ == 0) Record();
  }

  // One scan into the live map; its returns also into the obstacle map, where they stay: a
  // static world's surfaces are not erased by later rays grazing past them.
  void Sense() { Insert(SimulateLidar(world_, CameraPose{p_, yaw_, 0.0}, lidar_, &rng_)); }
  void SenseDepth() { Insert(SimulateDepth(world_, CameraPose{p_, yaw_, 0.0}, depth_, &rng_)); }
  void SenseDown() {
    Insert(SimulateDepth(world_, CameraPose{p_, yaw_, -0.5 * kPi}, down_, &rng_));
  }

  // A scan into the live map; its returns also into the obstacle map.
  void Insert(const Scan& scan) {
    map_.InsertScan(scan);
    for (size_t i = 0; i < scan.points.size(); ++i) {
      if (!scan.hit[i]) continue;
      const Vec3i idx = obstacles_.IndexOf(scan.points[i]);
      hits_.SetLogOdds(idx, 100.0f);
      // A return the reference map does not explain is dilated by a voxel sideways and
      // downward (not upward, which would close the gap over a box): the sparse beams leave
      // gaps (edges of box tops) that must not look free.
      const bool known = field_.ReferenceDistance(scan.points[i]) < o_.map.resolution_m;
      const int r = known ? 0 : 1;
      for (int dz = -r; dz <= 0; ++dz) {
        for (int dy = -r; dy <= r; ++dy) {
          for (int dx = -r; dx <= r; ++dx) {
            obstacles_.SetLogOdds(idx + Vec3i(dx, dy, dz), 100.0f);
            if (!known) unexplained_.SetLogOdds(idx + Vec3i(dx, dy, dz), 100.0f);
          }
        }
      }
    }
  }
  void Record() { result_.run.trajectory.push_back({t_, p_, v_, yaw_}); }

  const Scene& truth_;
  const SimOptions& o_;
  RayCaster world_;
  Solids solids_;
  LidarModel lidar_;
  DepthCameraModel depth_;
  int depth_every_ = 0;  // 0: no depth camera
  DepthCameraModel down_;
  int down_every_ = 0;    // 0: no down sensor
  VoxelMap map_;          // log-odds map of the range sensors (SPEC section 6)
  VoxelMap obstacles_;    // reference walls and every sensor return so far: what the planners avoid
  VoxelMap hits_;         // sensor returns only (no reference walls): what the sensors revealed
  VoxelMap unexplained_;  // the dilated returns the reference map does not explain
  VoxelMapField field_;
  MpcController mpc_;
  std::mt19937_64 rng_;                 // LiDAR range noise
  std::optional<ViewAdapter> adapter_;  // absent: nominal yaw
  int view_every_ = 10;
  double yaw_goal_ = 0.0;
  bool view_settled_ = true;  // the last view decision kept the nominal yaw
  std::chrono::steady_clock::time_point wall_start_;
  double phys_dt_ = 0.02;
  int ctrl_every_ = 5, lidar_every_ = 5, field_every_ = 10, record_every_ = 5;
  int64_t step_ = 0;
  double t_ = 0.0;
  Vec3 p_ = Vec3::Zero(), v_ = Vec3::Zero();
  double yaw_ = 0.0;
  bool in_contact_ = false;
  SimResult result_;
};

}  // namespace

SimResult RunMission(const Scene& truth, const Plan& plan, const SimOptions& given) {
  ValidateSimOptions(given);
  const auto wall_start = std::chrono::steady_clock::now();
  // The view-angle planner scores the plan's own cells with the plan's camera.
  SimOptions options = given;
  if (plan.settings.contains("camera") && plan.settings.at("camera").is_object()) {
    options.camera = CameraFromJson(plan.settings.at("camera"), options.camera);
  }
  if (plan.settings.contains("cell_size_m") && plan.settings.at("cell_size_m").is_number()) {
    options.cell_size_m = plan.settings.at("cell_size_m").get<double>();
  }
  Flight flight(truth, options);
  std::vector<Vec3> path = plan.path;
  const std::vector<int> at = ViewpointVertices(path, plan.viewpoints);
  std::vector<Unreachable> unreachable;
  size_t n = plan.viewpoints.size();
  const size_t first = std::min(static_cast<size_t>(options.first_viewpoint), n);
  if (options.max_viewpoints >= 0) {
    n = std::min(n, first + static_cast<size_t>(options.max_viewpoints));
  }
  int prev_vertex = -1;
  if (options.progress) options.progress(0, n - first);
  for (size_t i = first; i < n; ++i) {
    const Viewpoint& vp = plan.viewpoints[i];
    std::vector<Vec3> leg = {flight.position()};
    if (i == first && first > 0) {  // not from the plan's start: a leg searched on the map
      leg.push_back(vp.p);
      prev_vertex = at[i];
    } else if (at[i] >= 0) {
      for (int j = std::max(prev_vertex + 1, 0); j <= at[i]; ++j) leg.push_back(path[j]);
      prev_vertex = at[i];
    } else {
      leg.push_back(vp.p);
    }
    const std::string reason = flight.FlyLeg(plan.viewpoints, i, leg);
    if (!reason.empty()) unreachable.push_back({vp.id, reason});
    if (options.progress) options.progress(i + 1 - first, n - first);
  }
  SimResult r = flight.Finish();
  r.unreachable = std::move(unreachable);
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  Run& run = r.run;
  run.settings = plan.settings;
  run.settings["uav"]["radius_m"] = options.uav_radius_m;
  run.settings["adapt"] = options.adapt;
  run.settings["sim"] = SimOptionsToJson(options);
  run.plan = plan;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Unreachable& u : r.unreachable)
    list.push_back({{"id", u.viewpoint}, {"reason", u.reason}});
  run.metrics["duration_s"] = r.sim_time_s;
  run.metrics["collisions"] = r.collisions;
  run.metrics["min_clearance_m"] = r.min_clearance_m;
  run.metrics["unreachable_viewpoints"] = list;
  run.metrics["wall_time_s"] = r.wall_time_s;
  return r;
}

}  // namespace asip
