// The mission loop: the plan's viewpoints flown as cluster trajectories (or, in stop mode and
// where cluster flight hands a viewpoint over, as rest-to-rest legs along the plan's path).
#include "sim/mission.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "sim/flight.h"
#include "sim/sim_vehicle.h"
#include "sim/sortie_flight.h"

namespace asip {

namespace {

// A take-off farther than this from the plan's start is elsewhere (a resumed run) [m].
constexpr double kOffStartM = 1e-3;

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

}  // namespace

double TrueClearance(const Scene& truth, const Solids& solids, const Vec3& p) {
  double c = solids.InsideSolid(Xy(p)) ? 0.0 : solids.Clearance(Xy(p));
  if (p.z() < 0 || p.z() > truth.wall_height) c = 0.0;
  for (const Box& b : truth.obstacles) c = std::min(c, BoxClearance(p, b));
  return c;
}

SimOptions WithPlanCamera(const SimOptions& given, const Plan& plan) {
  SimOptions options = given;
  if (plan.settings.contains("camera") && plan.settings.at("camera").is_object()) {
    options.camera = CameraFromJson(plan.settings.at("camera"), options.camera);
  }
  if (plan.settings.contains("cell_size_m") && plan.settings.at("cell_size_m").is_number()) {
    options.cell_size_m = plan.settings.at("cell_size_m").get<double>();
  }
  return options;
}

void RecordRun(const Plan& plan, const SimOptions& options, SimResult* r) {
  Run& run = r->run;
  run.settings = plan.settings;
  run.settings["uav"]["radius_m"] = options.uav.radius_m;
  run.settings["adapt"] = options.view.adaptation != ViewAdaptation::kNominal;
  run.settings["sim"] = SimOptionsToJson(options);
  run.plan = plan;
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Unreachable& u : r->unreachable) {
    list.push_back({{"id", u.viewpoint}, {"reason", u.reason}});
  }
  run.metrics["duration_s"] = r->sim_time_s;
  run.metrics["collisions"] = r->collisions;
  run.metrics["min_clearance_m"] = r->min_clearance_m;
  run.metrics["unreachable_viewpoints"] = list;
  nlohmann::ordered_json replacements = nlohmann::ordered_json::array();
  for (const Replacement& x : r->replacements) {
    const Viewpoint& v = x.viewpoint;
    replacements.push_back({{"id", v.id},
                            {"replaces", x.replaces},
                            {"why", x.skipped ? "skipped" : "blocked"},
                            {"p", {v.p.x(), v.p.y(), v.p.z()}},
                            {"yaw", v.yaw},
                            {"cells", x.cells},
                            {"area_m2", x.area_m2}});
  }
  run.metrics["replacement_viewpoints"] = r->replacements.size();
  run.metrics["replacements"] = replacements;
  run.metrics["wall_time_s"] = r->wall_time_s;
  if (!r->stop_reason.empty()) run.metrics["stop_reason"] = r->stop_reason;
  if (r->battery.on) RecordBatteryLog(r->battery, &run.metrics);
  if (!r->resumes.empty()) {
    nlohmann::ordered_json resumes = nlohmann::ordered_json::array();
    for (const ResumeRecord& x : r->resumes) {
      resumes.push_back(
          {{"t", x.t}, {"p", {x.p.x(), x.p.y(), x.p.z()}}, {"viewpoints_left", x.viewpoints_left}});
    }
    run.metrics["resumes"] = std::move(resumes);
  }
}

namespace {

// Per viewpoint i, the plan's path points after viewpoint i - 1's vertex up to its own (just the
// viewpoint when it is not a vertex, or when the flight starts there off the plan's start: a
// later first viewpoint, or a take-off elsewhere).
sim_internal::Route MakeRoute(const Plan& plan, size_t first, const SimOptions& options) {
  sim_internal::Route route;
  route.viewpoints = plan.viewpoints;
  for (const Viewpoint& vp : plan.viewpoints) route.next_id = std::max(route.next_id, vp.id + 1);
  route.first_replacement_id = route.next_id;
  if (options.start) route.next_id = std::max(route.next_id, options.start->first_replacement_id);
  const bool off_start = first > 0 || (options.start && !plan.path.empty() &&
                                       (plan.path.front() - options.start->p).norm() > kOffStartM);
  const std::vector<int> at = ViewpointVertices(plan.path, plan.viewpoints);
  int prev_vertex = -1;
  route.legs.resize(plan.viewpoints.size());
  for (size_t i = 0; i < plan.viewpoints.size(); ++i) {
    route.plan_index.push_back(static_cast<int>(i));
    std::vector<Vec3>& leg = route.legs[i];
    if (i == first && off_start) {  // not from the plan's start: a leg searched on the map
      leg.push_back(plan.viewpoints[i].p);
      prev_vertex = at[i];
    } else if (at[i] >= 0) {  // along the plan's path from the previous viewpoint's vertex
      for (int j = std::max(prev_vertex + 1, 0); j <= at[i]; ++j) leg.push_back(plan.path[j]);
      prev_vertex = at[i];
    } else {
      leg.push_back(plan.viewpoints[i].p);
    }
  }
  return route;
}

}  // namespace

namespace sim_internal {

size_t FlyViewpoints(Flight* flight, Route* route, size_t i, size_t* end, size_t first,
                     std::vector<Unreachable>* unreachable, const SimOptions& options) {
  size_t& n = *end;
  const bool clusters = options.control.execution == ExecutionMode::kClusters;
  while (i < n && !flight->ReturningHome()) {
    if (clusters) {
      const ClusterExit x = flight->FlyClusters(route, i, n, unreachable);
      i = x.next;
      n = x.end;
      if (i >= n || flight->ReturningHome()) break;
      if (!x.handover) continue;
      flight->NoteHandover();
    }
    // A stop-mode leg: along the plan's path, or straight from where cluster flight handed
    // the viewpoint over (the guide search goes around what blocks it).
    std::vector<Vec3> leg = {flight->position()};
    if (clusters) {
      leg.push_back(route->viewpoints[i].p);
    } else {
      leg.insert(leg.end(), route->legs[i].begin(), route->legs[i].end());
    }
    const Viewpoint vp = route->viewpoints[i];
    const std::string reason = flight->FlyLeg(*route, i, leg);
    if (!reason.empty() && flight->ReturningHome()) break;  // not reached: for the next sortie
    if (!reason.empty()) unreachable->push_back({vp.id, reason});
    n += flight->AfterViewpoint(route, vp, reason.empty(), i + 1, n);
    ++i;
    if (options.progress) options.progress(i - first, n - first);
  }
  return i;
}

}  // namespace sim_internal

namespace {

// The viewpoints of `plan` flown with `vehicle` (viewpoints [first, n) of the limits): cluster
// flight with stop-mode legs where it hands a viewpoint over, or stop mode throughout; sortie
// by sortie on a battery when the plan has sorties or the options give a battery.
SimResult Fly(const Scene& reference, const Plan& plan, const SimOptions& options,
              Vehicle* vehicle) {
  sim_internal::Flight flight(reference, options, vehicle);
  std::vector<Unreachable> unreachable;
  size_t n = plan.viewpoints.size();
  const size_t first = std::min(static_cast<size_t>(options.limits.first_viewpoint), n);
  if (options.limits.max_viewpoints >= 0) {
    n = std::min(n, first + static_cast<size_t>(options.limits.max_viewpoints));
  }
  sim_internal::Route route = MakeRoute(plan, first, options);
  if (std::optional<sim_internal::SortieRoute> sorties =
          sim_internal::PlanSortieRoute(plan, options, flight.position(), route, first, n)) {
    return sim_internal::FlySorties(&flight, std::move(*sorties), options);
  }
  flight.SetProgressRange(first, n - first, &unreachable);
  flight.ExpectRoute(route, first, n);
  if (options.progress) options.progress(0, n - first);
  sim_internal::FlyViewpoints(&flight, &route, first, &n, first, &unreachable, options);
  SimResult r = flight.Finish();
  r.unreachable = std::move(unreachable);
  return r;
}

}  // namespace

SimResult RunMission(const Scene& truth, const Plan& plan, const SimOptions& given) {
  ValidateSimOptions(given);
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions options = WithPlanCamera(given, plan);
  SimVehicle vehicle(truth, options);
  SimResult r = Fly(truth, plan, options, &vehicle);
  vehicle.TrueTrajectory(&r.run.trajectory);  // coverage and length on the true state
  r.min_person_distance_m = vehicle.min_person_distance_m();
  r.collisions = vehicle.collisions();
  r.min_clearance_m = std::isfinite(vehicle.min_clearance_m()) ? vehicle.min_clearance_m() : 0.0;
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  RecordRun(plan, options, &r);
  return r;
}

SimResult FlyMission(const Scene& reference, const Plan& plan, const SimOptions& given,
                     Vehicle* vehicle) {
  ValidateSimOptions(given);
  const auto wall_start = std::chrono::steady_clock::now();
  const SimOptions options = WithPlanCamera(given, plan);
  SimResult r = Fly(reference, plan, options, vehicle);
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  RecordRun(plan, options, &r);
  return r;
}

}  // namespace asip
