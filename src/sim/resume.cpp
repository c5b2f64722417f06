// Resuming an interrupted run (see resume.h).
#include "sim/resume.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <utility>

#include "common/error.h"
#include "world/solids.h"

namespace asip {

namespace {

// metrics[key], an empty array when absent.
const nlohmann::ordered_json& ArrayOf(const nlohmann::ordered_json& metrics, const char* key) {
  static const nlohmann::ordered_json kNone = nlohmann::ordered_json::array();
  return metrics.contains(key) ? metrics.at(key) : kNone;
}

// The interrupted run as the simulator's result: what the resumed flight's is added to. Its
// skips are those of its own (a skip for the mission's end is flown again).
SimResult PriorResult(const Run& run) {
  SimResult r;
  r.run = run;
  const nlohmann::ordered_json& m = run.metrics;
  r.collisions = m.value("collisions", 0);
  r.min_clearance_m = m.value("min_clearance_m", std::numeric_limits<double>::infinity());
  r.wall_time_s = m.value("wall_time_s", 0.0);
  for (const nlohmann::ordered_json& u : ArrayOf(m, "unreachable_viewpoints")) {
    const std::string reason = u.at("reason").get<std::string>();
    if (!EndedWithMission(run, reason)) r.unreachable.push_back({u.at("id").get<int>(), reason});
  }
  for (const nlohmann::ordered_json& x : ArrayOf(m, "replacements")) {
    Replacement rep;
    rep.viewpoint.id = x.at("id").get<int>();
    const std::vector<double> p = x.at("p").get<std::vector<double>>();
    rep.viewpoint.p = Vec3(p.at(0), p.at(1), p.at(2));
    rep.viewpoint.yaw = x.at("yaw").get<double>();
    rep.replaces = x.at("replaces").get<int>();
    rep.skipped = x.at("why").get<std::string>() == "skipped";
    rep.cells = x.at("cells").get<int>();
    rep.area_m2 = x.at("area_m2").get<double>();
    r.replacements.push_back(rep);
  }
  const nlohmann::ordered_json sim = m.value("sim", nlohmann::ordered_json::object());
  r.mpc_solves = sim.value("mpc_solves", 0);
  r.mpc_braking = sim.value("mpc_braking", 0);
  r.replans = sim.value("replans", 0);
  r.guard_brakes = sim.value("guard_brakes", 0);
  r.static_plans = sim.value("static_plans", 0);
  r.static_fallbacks = sim.value("static_fallbacks", 0);
  r.view_decisions = sim.value("view_decisions", 0);
  r.view_adapted = sim.value("view_adapted", 0);
  r.view_decision_time_s = sim.value("view_decision_time_s", 0.0);
  r.position_shifts = sim.value("position_shifts", 0);
  r.direct_tracking = sim.value("direct_tracking", 0);
  r.cluster_plans = sim.value("cluster_plans", 0);
  r.motion_replans = sim.value("motion_replans", 0);
  r.handovers = sim.value("handovers", 0);
  r.battery = BatteryLogFromMetrics(m);
  for (const nlohmann::ordered_json& x : ArrayOf(m, "resumes")) {
    const std::vector<double> p = x.at("p").get<std::vector<double>>();
    r.resumes.push_back({x.at("t").get<double>(), Vec3(p.at(0), p.at(1), p.at(2)),
                         x.at("viewpoints_left").get<int>()});
  }
  return r;
}

// The battery logs one after the other, the later sorties numbered on.
void AppendBatteryLog(BatteryLog later, BatteryLog* log) {
  if (!later.on) return;
  if (!log->on) {
    *log = std::move(later);
    return;
  }
  const int first = static_cast<int>(log->sorties.size());
  for (SortieRecord& s : later.sorties) {
    s.id += first;
    log->sorties.push_back(std::move(s));
  }
  log->early_returns += later.early_returns;
  log->battery_deaths += later.battery_deaths;
}

// `after` (the resumed flight) appended to `prior` (the interrupted run), the full plan's.
SimResult Joined(SimResult prior, SimResult after) {
  SimResult r = std::move(after);
  std::vector<TrajectorySample>& traj = prior.run.trajectory;
  for (const TrajectorySample& q : r.run.trajectory) {
    if (q.t > traj.back().t) traj.push_back(q);  // the take-off sample repeats the last one
  }
  r.run.trajectory = std::move(traj);
  prior.run.visits.insert(prior.run.visits.end(), r.run.visits.begin(), r.run.visits.end());
  r.run.visits = std::move(prior.run.visits);
  prior.unreachable.insert(prior.unreachable.end(), r.unreachable.begin(), r.unreachable.end());
  r.unreachable = std::move(prior.unreachable);
  prior.replacements.insert(prior.replacements.end(), r.replacements.begin(), r.replacements.end());
  r.replacements = std::move(prior.replacements);
  r.collisions += prior.collisions;
  r.min_clearance_m = std::min(r.min_clearance_m, prior.min_clearance_m);
  r.wall_time_s += prior.wall_time_s;
  r.mpc_solves += prior.mpc_solves;
  r.mpc_braking += prior.mpc_braking;
  r.replans += prior.replans;
  r.guard_brakes += prior.guard_brakes;
  r.static_plans += prior.static_plans;
  r.static_fallbacks += prior.static_fallbacks;
  r.view_decisions += prior.view_decisions;
  r.view_adapted += prior.view_adapted;
  r.view_decision_time_s += prior.view_decision_time_s;
  r.position_shifts += prior.position_shifts;
  r.direct_tracking += prior.direct_tracking;
  r.cluster_plans += prior.cluster_plans;
  r.motion_replans += prior.motion_replans;
  r.handovers += prior.handovers;
  AppendBatteryLog(std::move(r.battery), &prior.battery);
  r.battery = std::move(prior.battery);
  prior.resumes.insert(prior.resumes.end(), r.resumes.begin(), r.resumes.end());
  r.resumes = std::move(prior.resumes);
  return r;
}

}  // namespace

bool EndedWithMission(const Run& run, const std::string& reason) {
  const std::string stop = run.metrics.value("stop_reason", std::string());
  if (!stop.empty() && reason == stop) return true;
  const bool timed_out =
      run.metrics.contains("sim") && run.metrics.at("sim").value("timed_out", false);
  return timed_out && reason.find("time limit of") != std::string::npos;
}

ResumePoint ResumePointOf(const Run& run, const std::string& run_file) {
  if (!run.plan) {
    throw InputError(fmt::format(
        "{}: no plan inside: a run to resume records the plan it flew (`plan`)", run_file));
  }
  if (run.trajectory.empty()) {
    throw InputError(fmt::format("{}: trajectory: empty, nothing to resume from", run_file));
  }
  std::set<int> done;
  for (const Visit& v : run.visits) done.insert(v.viewpoint);
  for (const nlohmann::ordered_json& u : ArrayOf(run.metrics, "unreachable_viewpoints")) {
    if (!EndedWithMission(run, u.at("reason").get<std::string>())) {
      done.insert(u.at("id").get<int>());
    }
  }
  ResumePoint rp;
  for (const Viewpoint& vp : run.plan->viewpoints) {
    if (done.count(vp.id) > 0) {
      rp.done.push_back(vp.id);
    } else {
      ++rp.left;
    }
  }
  if (rp.left == 0) {
    throw InputError(fmt::format(
        "{}: every viewpoint of its plan was visited or skipped: nothing to resume", run_file));
  }
  const TrajectorySample& last = run.trajectory.back();
  rp.start.t = last.t;
  rp.start.p = last.p;
  rp.start.yaw = last.yaw;
  // Replacements of the resumed flight get ids after every id the run has used.
  int next_id = 0;
  for (const Viewpoint& vp : run.plan->viewpoints) next_id = std::max(next_id, vp.id + 1);
  for (const int id : done) next_id = std::max(next_id, id + 1);
  for (const Visit& v : run.visits) next_id = std::max(next_id, v.viewpoint + 1);
  rp.start.first_replacement_id = next_id;
  std::sort(rp.done.begin(), rp.done.end());
  return rp;
}

Plan RemainingPlan(const Plan& plan, const std::vector<int>& done) {
  const auto is_done = [&done](int id) { return std::binary_search(done.begin(), done.end(), id); };
  Plan rest = plan;
  rest.viewpoints.clear();
  for (const Viewpoint& vp : plan.viewpoints) {
    if (!is_done(vp.id)) rest.viewpoints.push_back(vp);
  }
  rest.sorties.clear();
  for (Sortie s : plan.sorties) {
    if (std::all_of(s.viewpoints.begin(), s.viewpoints.end(), is_done)) continue;
    s.id = static_cast<int>(rest.sorties.size());
    rest.sorties.push_back(std::move(s));
  }
  return rest;
}

SimResult ResumeMission(const Scene& truth, const Run& interrupted, const std::string& run_file,
                        const SimOptions& options) {
  const ResumePoint rp = ResumePointOf(interrupted, run_file);
  const Vec3& p = rp.start.p;
  if (TrueClearance(truth, Solids(truth), p) <= 0.0) {
    throw InputError(fmt::format(
        "{}: its last position ({:.3f}, {:.3f}, {:.3f}) is not in the free space of the scene: "
        "the run is not of this scene",
        run_file, p.x(), p.y(), p.z()));
  }
  SimOptions o = options;
  o.start = rp.start;
  SimResult after = RunMission(truth, RemainingPlan(*interrupted.plan, rp.done), o);
  after.resumes.push_back({rp.start.t, p, rp.left});
  SimResult r = Joined(PriorResult(interrupted), std::move(after));
  RecordRun(*interrupted.plan, WithPlanCamera(o, *interrupted.plan), &r);
  return r;
}

}  // namespace asip
