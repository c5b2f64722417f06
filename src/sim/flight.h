// The mission's flight state and its per-step work, shared by the two execution modes: stop
// mode's legs (FlyLeg, here) and cluster flight (FlyClusters, in cluster_flight.cpp). Internal
// to the simulator.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "sim/coverage_repair.h"
#include "sim/leg_planner.h"
#include "sim/link_watch.h"
#include "sim/live_maps.h"
#include "sim/mission.h"
#include "sim/path_follow.h"
#include "sim/safety_guard.h"
#include "sim/sim_sensors.h"
#include "sim/timed_path.h"
#include "sim/vehicle.h"

namespace asip {
namespace sim_internal {

/// The plan as the mission flies it, with the replacement viewpoints that coverage repair
/// inserts.
struct Route {
  std::vector<Viewpoint> viewpoints;
  /// Per viewpoint, the plan path's points after the previous viewpoint's, ending at it (just
  /// the viewpoint where the leg is searched on the live map).
  std::vector<std::vector<Vec3>> legs;
  /// Per viewpoint, its index in the plan; a replacement's is that of the viewpoint it stands
  /// in for.
  std::vector<int> plan_index;
  int next_id = 0;  ///< the id of the next replacement; ids from the first one's are replacements
  int first_replacement_id = 0;

  /// Inserts `vp` before index `at`, standing in for plan viewpoint `plan_index`; the leg to
  /// it and the one from it to the next viewpoint are searched on the live map.
  void Insert(size_t at, const Viewpoint& vp, int plan_index);
};

class SortieWatch;

/// Where cluster flight ended.
struct ClusterExit {
  size_t next = 0;        ///< the viewpoint to fly next
  size_t end = 0;         ///< the end of the viewpoints to fly (grown by replacements)
  bool handover = false;  ///< viewpoint `next` needs a stop-mode leg (else fly clusters on)
};

// Failed MPC solves in a row (braking, or kept previous inputs, which run out) after which
// the leg is re-planned [1].
constexpr int kReplanAfterBrakes = 5;
// Direct tracking after this many failed solves in a row, with these gains [1/s^2, 1/s].
constexpr int kTrackAfterBrakes = 10;
constexpr double kTrackKp = 2.0, kTrackKd = 1.5;
// No progress for this long past replan_after_s: the guard treats the MPC as stuck [s].
constexpr double kStuckAfterReplan = 1.0;
// The wall clock is read every this many physics steps [1].
constexpr int kWallClockEvery = 500;

// What one FlyTo keeps between control periods.
struct LegState {
  Vec3 goal;
  double give_up_after_s;
  PathFollower follow;
  double best = std::numeric_limits<double>::infinity();  // least distance left so far [m]
  double last_progress = 0.0;  // when the distance left last fell by progress_step_m [s]
  bool replanned = false;      // re-planned since the last progress
  int braking_run = 0;         // failed MPC solves in a row
  double arrived_at = -1.0;    // when the UAV first came within the tolerance of goal [s]
  bool dwell_over = false;     // max_dwell_s spent at the goal: the nominal yaw, then done
  Vec3 a = Vec3::Zero();       // the acceleration applied until the next control period
};

// Everything that changes while flying, with the per-step work. It flies `vehicle` over the
// reference scene (its walls; obstacles, if listed, are not used) and sees only the vehicle's
// state and scans.
class Flight {
 public:
  Flight(const Scene& reference, const SimOptions& o, Vehicle* vehicle)
      : o_(o),
        vehicle_(*vehicle),
        maps_(reference, o),
        watch_(o, &maps_, vehicle->NeedsLinkWatch()),
        field_(maps_.field()),
        legs_(field_, o.uav, reference.wall_height, o.control.legs),
        mpc_(o.uav, MpcOpts(o)),
        wall_height_(reference.wall_height),
        wall_start_(std::chrono::steady_clock::now()) {
    const SimControlOptions& c = o.control;
    phys_dt_ = 1.0 / c.physics_hz;
    ctrl_every_ = StepsPer(c.physics_hz, c.control_hz);
    record_every_ = StepsPer(c.physics_hz, c.record_hz);
    vehicle_.Start(&maps_);
    Sync();
    if (o.view.adaptation != ViewAdaptation::kNominal) {
      adapter_.emplace(reference, o.camera, o.cell_size_m, o.view);
      view_every_ = StepsPer(c.physics_hz, o.view.planner.update_hz);
    }
    if (o.repair.enabled) {
      repair_.emplace(reference, o.camera, o.cell_size_m, o.repair);
      repair_every_ = StepsPer(c.physics_hz, o.repair.track_hz);
    }
    maps_.Start(p_);
    Record();
  }

  // Flies toward viewpoint vps[i] along `leg`; returns "" when reached, else the reason to
  // skip. With view adaptation the yaw follows the view-angle planner, and the viewpoint is
  // done once the planner is back at the nominal yaw (or after max_dwell_s there).
  std::string FlyLeg(const Route& route, size_t i, std::vector<Vec3> leg) {
    route_ = &route;
    const std::vector<Viewpoint>& vps = route.viewpoints;
    const Viewpoint& vp = vps[i];
    const std::string reason = FlyTo(vps, i, vp.p, std::move(leg), o_.limits.give_up_after_s);
    if (!reason.empty()) return reason;
    result_.run.visits.push_back({vp.id, t_, yaw_});
    if (adapter_ && o_.view.adaptation == ViewAdaptation::kYawAndPosition) {
      // Beyond the paper: step sideways or back, within max_offset_m, to see past the obstacle.
      const std::optional<Vec3> q =
          adapter_->ShiftedPosition(maps_.obstacles(), field_, vp, p_, o_.uav.radius_m);
      if (q) {
        ++result_.position_shifts;
        FlyTo(vps, i, *q, {p_, *q}, o_.limits.replan_after_s);  // best effort: no visit, no skip
      }
    }
    return "";
  }

  /// Flies viewpoints [next, end) of `route` as cluster trajectories (cluster_flight.cpp) until
  /// one needs a stop-mode leg (FlyLeg): one passed without a visit, one whose view the
  /// view-angle planner adapts, one without progress, or the time limit; or until coverage
  /// repair inserts replacements. Skips go to *unreachable.
  ClusterExit FlyClusters(Route* route, size_t next, size_t end,
                          std::vector<Unreachable>* unreachable);

  /// Coverage repair (flight_repair.cpp): every viewpoint of `route` in [from, end) is expected
  /// to see its nominal cells.
  void ExpectRoute(const Route& route, size_t from, size_t end);
  /// After viewpoint `vp` was visited or skipped: replacements for the cells lost with it,
  /// inserted into `route` at the cheapest places in [from, end]. Returns how many.
  size_t AfterViewpoint(Route* route, const Viewpoint& vp, bool visited, size_t from, size_t end);

  SimResult Finish() {
    if (step_ % record_every_ != 0) Record();
    if (adapter_) {
      result_.view_decisions = adapter_->decisions();
      result_.view_adapted = adapter_->adapted_decisions();
      result_.view_decision_time_s = adapter_->decision_time_s();
    }
    result_.static_plans = legs_.static_plans();
    result_.static_fallbacks = legs_.static_fallbacks();
    result_.sim_time_s = t_;
    const std::string abort = vehicle_.StopReason();  // the operator's, before the link's
    result_.stop_reason = abort.empty() ? watch_.stop_reason() : abort;
    result_.link_holds = watch_.holds();
    result_.link_hold_s = watch_.held_s();
    return std::move(result_);
  }

  /// The battery and the sorties (sortie_flight.h), which must outlive the flight; null: none.
  void SetSortieWatch(SortieWatch* watch) { sorties_ = watch; }
  /// Flies to the landing point `land` on a leg searched on the live map, holding the yaw;
  /// "" when there, else why not (sortie_flight.cpp).
  std::string FlyHome(const Vec3& land);
  /// Whether the battery sends the UAV home now (the sortie is abandoned where it is).
  bool ReturningHome() const;
  /// Why the mission ends now (a stop of the vehicle, the link watch, a time limit, the
  /// battery); "" while it goes on.
  std::string StopReason() {
    const bool homing = homing_;
    homing_ = true;  // a call home is no reason to stop
    std::string stop = TimeLimit();
    homing_ = homing;
    return stop;
  }
  double time() const { return t_; }  ///< mission time now [s]
  const std::vector<Visit>& visits() const { return result_.run.visits; }

  const Vec3& position() const { return p_; }
  /// The live maps (what the flight has seen so far).
  const LiveMaps& maps() const { return maps_; }
  const Vec3& velocity() const { return v_; }
  void NoteHandover() { ++result_.handovers; }
  /// The progress callback counts viewpoints from `first` out of `total`; the observer's skips
  /// are the size of *skips (the mission's list).
  void SetProgressRange(size_t first, size_t total, const std::vector<Unreachable>* skips) {
    progress_first_ = first;
    progress_total_ = total;
    skips_ = skips;
  }

 private:
  static MpcOptions MpcOpts(const SimOptions& o) {
    MpcOptions m = o.control.mpc;
    m.dt = 1.0 / o.control.control_hz;
    m.map_resolution_m = o.map.resolution_m;
    return m;
  }

  // Flies to `goal` along `leg` with viewpoint vps[i]'s yaw as the nominal one.
  std::string FlyTo(const std::vector<Viewpoint>& vps, size_t i, const Vec3& goal,
                    std::vector<Vec3> leg, double give_up_after_s) {
    const Viewpoint& vp = vps[i];
    current_ = i;
    yaw_goal_ = vp.yaw;
    view_settled_ = true;
    // Before planning a leg that cannot be flown.
    if (std::string stop = vehicle_.StopReason(); !stop.empty()) return stop;
    if (!watch_.stop_reason().empty()) return watch_.stop_reason();
    if (t_ >= o_.limits.max_duration_s) return MissionTimeOut();
    LegState s{goal, give_up_after_s, PathFollower(legs_.Plan(leg), o_.control.follow)};
    s.last_progress = t_;
    for (;;) {
      if (const std::string stop = TimeLimit(); !stop.empty()) return stop;
      if (step_ % ctrl_every_ == 0) {
        if (const std::string skip = Control(&s); !skip.empty()) return skip;
      }
      SteerYaw(vps, i, s);
      Step(s.a, yaw_goal_);
      if (Arrived(vp, &s)) return "";
    }
  }

  // The mission's time limit is reached: the reason, and the run marked timed out.
  std::string MissionTimeOut() {
    result_.timed_out = true;
    return fmt::format("mission time limit of {:g} s reached", o_.limits.max_duration_s);
  }

  // "" while within the simulated and the computation time limits and the vehicle goes on,
  // else the reason to stop.
  std::string TimeLimit() {
    if (std::string stop = vehicle_.StopReason(); !stop.empty()) return stop;
    if (sorties_) {
      if (std::string stop = BatteryStop(); !stop.empty()) return stop;
    }
    if (!watch_.stop_reason().empty()) return watch_.stop_reason();
    if (t_ >= o_.limits.max_duration_s) return MissionTimeOut();
    const double wall_limit = o_.limits.max_wall_time_s;
    if (wall_limit > 0 && step_ % kWallClockEvery == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count() >
            wall_limit) {
      result_.timed_out = true;
      return fmt::format("computation time limit of {:g} s reached", wall_limit);
    }
    return "";
  }

  // One control period: skips a goal inside an obstacle or without progress, re-plans a
  // stalled leg, and sets s->a from the MPC (or direct tracking) through the guard.
  std::string Control(LegState* s) {
    if (AnyOccupiedWithin(maps_.hits(), s->goal, o_.uav.radius_m)) {
      return fmt::format("inside an obstacle seen by the sensors (a return within {:g} m)",
                         o_.uav.radius_m);
    }
    s->follow.Advance(p_);
    const double remaining = s->follow.Remaining(p_);
    if (remaining < s->best - o_.limits.progress_step_m) {
      s->best = remaining;
      s->last_progress = t_;
      s->replanned = false;
    }
    if (t_ - s->last_progress > s->give_up_after_s) return GiveUpReason(*s);
    if ((!s->replanned && t_ - s->last_progress > o_.limits.replan_after_s) ||
        s->braking_run == kReplanAfterBrakes) {
      Replan(s);
    }
    s->a = ControlInput(s);
    return "";
  }

  // Why a leg without progress for give_up_after_s is given up.
  std::string GiveUpReason(const LegState& s) const {
    if (s.arrived_at >= 0) {
      return fmt::format("reached, but position and yaw were not held there together within {:g} s",
                         s.give_up_after_s);
    }
    // Diagnose: a goal never seen free, behind occupied voxels near it, is inside one.
    const bool hidden = maps_.map().State(s.goal) != VoxelState::kFree &&
                        maps_.map().FirstOccupied(p_, s.goal).has_value() &&
                        AnyOccupiedWithin(maps_.hits(), s.goal, o_.limits.inside_probe_m);
    // ... and a goal that the live map's grid search cannot reach is closed off.
    const bool closed_off = !hidden && !legs_.Connected(p_, s.goal);
    return fmt::format("{}no progress for {:g} s",
                       hidden       ? "inside an obstacle seen by the sensors: "
                       : closed_off ? "no path on the live map (obstacles the sensors "
                                      "found close it off): "
                                    : "",
                       s.give_up_after_s);
  }

  // The rest of the leg re-planned on the live map from where the UAV is, the MPC restarted.
  void Replan(LegState* s) {
    std::vector<Vec3> rest = {p_};
    for (const Vec3& q : s->follow.PointsAhead()) rest.push_back(q);
    s->follow = PathFollower(legs_.Plan(rest), o_.control.follow);
    mpc_.Reset();
    s->replanned = true;
    ++result_.replans;
  }

  // The MPC's first input toward the follower's reference; direct tracking after a run of
  // failed solves (a gap narrower than its margins); then the safety guard.
  Vec3 ControlInput(LegState* s) {
    s->follow.set_speed_cap(adapter_ && !view_settled_ ? o_.view.look_speed_m_s
                                                       : std::numeric_limits<double>::infinity());
    return TrackReference(s->follow.Reference(mpc_.options().horizon, mpc_.options().dt),
                          s->last_progress, &s->braking_run);
  }

  // The MPC's first input toward `ref`, direct tracking after a run of failed solves, then the
  // safety guard (which also brakes after no progress since `last_progress` for long).
  Vec3 TrackReference(const std::vector<MpcState>& ref, double last_progress, int* braking_run) {
    if (o_.observer) last_reference_ = ref;
    const MpcSolution sol = mpc_.Solve({p_, v_}, ref, field_);
    ++result_.mpc_solves;
    Vec3 a = sol.a.empty() ? Vec3::Zero() : sol.a.front();
    if (sol.status == MpcStatus::kBraking) ++result_.mpc_braking;
    *braking_run = sol.status == MpcStatus::kSolved ? 0 : *braking_run + 1;
    if (*braking_run >= kTrackAfterBrakes) {
      // Track the reference directly; the guard below still keeps the radius.
      const double a_max = o_.uav.a_max_m_s2;
      a = (kTrackKp * (ref[1].p - p_) + kTrackKd * (ref[1].v - v_))
              .cwiseMax(-a_max)
              .cwiseMin(a_max);
      ++result_.direct_tracking;
    }
    const bool stuck = t_ - last_progress > o_.limits.replan_after_s + kStuckAfterReplan;
    const GuardDecision g =
        GuardInput(field_, {p_, v_, ref[1].v, mpc_.options().dt}, a,
                   sol.status == MpcStatus::kBraking || stuck, o_.uav, o_.map.resolution_m);
    if (g.overridden) ++result_.guard_brakes;
    return g.a;
  }

  // The yaw to turn toward: the view-angle planner's at its rate, the nominal one without it
  // or once the dwell at the goal is over.
  void SteerYaw(const std::vector<Viewpoint>& vps, size_t i, const LegState& s) {
    if (adapter_ && s.dwell_over) {  // the adapted views had their time: back to nominal
      yaw_goal_ = vps[i].yaw;
      view_settled_ = true;
    } else if (adapter_ && step_ % view_every_ == 0) {
      const ViewDecision d = adapter_->Update(maps_.obstacles(), maps_.map(), maps_.unexplained(),
                                              CameraPose{p_, yaw_, 0.0}, vps, i);
      yaw_goal_ = d.yaw;
      view_settled_ = !d.adapted;
    } else if (!adapter_) {
      yaw_goal_ = vps[i].yaw;
    }
  }

  // Whether the UAV is at the goal with the view settled and the nominal yaw; notes the
  // arrival and the end of the dwell there.
  bool Arrived(const Viewpoint& vp, LegState* s) {
    const bool there = (p_ - s->goal).norm() <= o_.control.reach_tolerance_m;
    if (there && s->arrived_at < 0) s->arrived_at = t_;
    s->dwell_over =
        s->dwell_over || (there && adapter_ && t_ - s->arrived_at >= o_.view.max_dwell_s);
    return there && view_settled_ &&
           std::abs(WrapAngle(yaw_ - vp.yaw)) <= o_.control.yaw_tolerance_rad;
  }

  // The battery (sortie_flight.cpp): one physics step's drain, the way home re-estimated when
  // due; the reason to stop (a flat battery, a failed way home) or to head home, "" for none.
  void DrainBattery();
  std::string BatteryStop() const;

  // Cluster flight (cluster_flight.cpp).
  struct Chunk;
  void ExtendChunk(const Route& route, size_t end, Chunk* c) const;
  bool PlanChunk(Chunk* c, bool in_motion);
  // Skips the chunk's viewpoints (but `next`) that the live map shows inside an obstacle;
  // each goes to *skipped.
  bool SkipInside(Chunk* c, size_t next, std::vector<Unreachable>* unreachable,
                  std::vector<Viewpoint>* skipped);
  bool PathBlocked(const Chunk& c) const;
  bool Visited(const Viewpoint& vp) const;
  // Past `next` (when past_next) and the skipped viewpoints after it, each counted as done.
  size_t PastDone(size_t next, size_t end, bool past_next);
  // Drops what lies behind the UAV and re-plans from its position and velocity.
  bool ReplanChunk(const Route& route, size_t next, size_t end, bool extend, Chunk* c);
  // One control period of cluster flight: skips, progress, re-plans, the MPC's input into
  // c->a; false when viewpoint `next` needs a stop-mode leg.
  bool ClusterControl(Route* route, size_t next, size_t* end, Chunk* c,
                      std::vector<Unreachable>* unreachable);
  bool Skipped(size_t i) const { return skipped_ids_.count(route_->viewpoints[i].id) > 0; }
  // Drops the points up to and including viewpoint `visited`.
  void DropThrough(int visited, Chunk* c) const;

  // One physics step of the vehicle under `a` toward yaw_goal, its scans into the maps, the
  // field update, the trajectory record.
  void Step(const Vec3& a, double yaw_goal) {
    const bool control = step_ % ctrl_every_ == 0;
    if (control && o_.observer) Observe();
    vehicle_.Step(a, yaw_goal, control, &watch_);
    ++step_;
    Sync();
    maps_.Update(step_, p_);
    if (sorties_) DrainBattery();
    if (repair_ && step_ % repair_every_ == 0) {
      repair_->Track(CameraPose{p_, yaw_, 0.0}, maps_.unexplained());
    }
    if (step_ % record_every_ == 0) Record();
    if (watch_.Observe(vehicle_.state(), a) != LinkWatch::Action::kFly) HoldWhileStale();
  }

  // The link watch (link_watch.h): while the scans or the odometry are stale the flight logic
  // waits, the vehicle braking and holding (or landing), as over a ROS link; the time limits
  // still end the mission.
  void HoldWhileStale() {
    while (watch_.action() != LinkWatch::Action::kFly && watch_.stop_reason().empty() &&
           TimeLimit().empty()) {
      const Vec3 a = watch_.Input();
      vehicle_.Step(a, yaw_, step_ % ctrl_every_ == 0, &watch_);
      ++step_;
      Sync();
      maps_.Update(step_, p_);
      if (sorties_) DrainBattery();
      if (step_ % record_every_ == 0) Record();
      watch_.Observe(vehicle_.state(), a);
    }
    mpc_.Reset();
  }

  // The progress to the observer.
  void Observe() const {
    const int plan_index = route_ && current_ < route_->plan_index.size()
                               ? route_->plan_index[current_]
                               : static_cast<int>(current_);
    o_.observer({t_, plan_index, static_cast<int>(result_.run.visits.size()),
                 skips_ ? static_cast<int>(skips_->size()) : 0, static_cast<int>(progress_total_),
                 &last_reference_, &result_.run.visits, skips_, &maps_});
  }

  // The vehicle's state into the flight's copy.
  void Sync() {
    const VehicleState s = vehicle_.state();
    t_ = s.t;
    p_ = s.p;
    v_ = s.v;
    yaw_ = s.yaw;
  }

  // A trajectory sample of the run.
  void Record() { result_.run.trajectory.push_back({t_, p_, v_, yaw_}); }

  const SimOptions& o_;
  Vehicle& vehicle_;
  LiveMaps maps_;
  LinkWatch watch_;             // scans pass through it into maps_
  const VoxelMapField& field_;  // maps_'s
  LegPlanner legs_;
  MpcController mpc_;
  std::optional<ViewAdapter> adapter_;  // absent: nominal yaw
  int view_every_ = 10;
  std::optional<CoverageRepair> repair_;  // absent: no replacements
  int repair_every_ = 25;
  double wall_height_ = 0.0;
  double yaw_goal_ = 0.0;
  bool view_settled_ = true;  // the last view decision kept the nominal yaw
  std::chrono::steady_clock::time_point wall_start_;
  double phys_dt_ = 0.02;
  int ctrl_every_ = 5, record_every_ = 5;
  int64_t step_ = 0;
  double t_ = 0.0;
  Vec3 p_ = Vec3::Zero(), v_ = Vec3::Zero();
  double yaw_ = 0.0;
  SimResult result_;
  const Route* route_ = nullptr;         // the route flown
  std::unordered_set<int> skipped_ids_;  // viewpoints skipped in cluster flight
  size_t progress_first_ = 0, progress_total_ = 0;
  size_t current_ = 0;                               // the viewpoint flown to
  const std::vector<Unreachable>* skips_ = nullptr;  // the mission's skips
  SortieWatch* sorties_ = nullptr;                   // the battery; null: none
  bool homing_ = false;                              // flying home: no call to head home
  std::vector<MpcState> last_reference_;             // the last MPC reference (observed)
};

}  // namespace sim_internal
}  // namespace asip
