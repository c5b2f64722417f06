// The sorties flown on a battery (see sortie_flight.h).
#include "sim/sortie_flight.h"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "world/flight_time.h"

namespace asip {
namespace sim_internal {

namespace {

// The landing point counts as reached within reach_tolerance_m below this speed [m/s].
constexpr double kLandingSpeed = 0.2;
// Fresh searches of a way home that makes no progress before the mission stops [1].
constexpr int kHomeAttempts = 3;
// A path vertex this near a viewpoint is the viewpoint's [m].
constexpr double kVertexMatch = 1e-3;
// The reserve when neither the options nor the plan give one (the planner's default) [-].
constexpr double kDefaultReserve = 0.2;

std::string Point(const Vec3& p) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f})", p.x(), p.y(), p.z());
}

// A number of the plan's settings.sorties record; `fallback` when absent.
double SortieSetting(const Plan& plan, const char* key, double fallback) {
  if (!plan.settings.contains("sorties") || !plan.settings.at("sorties").is_object()) {
    return fallback;
  }
  const nlohmann::ordered_json& s = plan.settings.at("sorties");
  return s.contains(key) && s.at(key).is_number() ? s.at(key).get<double>() : fallback;
}

// Appends the plan's sortie `s` to `route`: its viewpoints, each with the piece of the sortie's
// path after the previous viewpoint's vertex up to its own (just the viewpoint where the path
// does not pass through it: searched on the live map).
void AppendSortie(const Plan& plan, const Sortie& s, const std::unordered_map<int, size_t>& index,
                  Route* route) {
  size_t from = 0;
  for (int id : s.viewpoints) {
    const auto it = index.find(id);
    if (it == index.end()) continue;
    const Viewpoint& vp = plan.viewpoints[it->second];
    std::vector<Vec3> leg;
    for (size_t j = from; j < s.path.size(); ++j) {
      if ((s.path[j] - vp.p).norm() < kVertexMatch) {
        leg.assign(s.path.begin() + static_cast<std::ptrdiff_t>(from),
                   s.path.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        from = j + 1;
        break;
      }
    }
    if (leg.empty()) leg = {vp.p};
    route->viewpoints.push_back(vp);
    route->legs.push_back(std::move(leg));
    route->plan_index.push_back(static_cast<int>(it->second));
  }
}

// Viewpoints [i, end of sortie k) move to the front of sortie k + 1 (appended, taking off and
// landing where sortie k lands, when k is the last); their legs from the new home and on to
// the next sortie's first viewpoint are searched on the live map. Returns their ids.
std::vector<int> Defer(size_t k, size_t i, SortieRoute* sr) {
  std::vector<RouteSortie>& sorties = sr->sorties;
  Route& route = sr->route;
  const size_t end = sorties[k].end;
  std::vector<int> ids;
  if (i >= end) return ids;
  for (size_t j = i; j < end; ++j) ids.push_back(route.viewpoints[j].id);
  if (k + 1 == sorties.size()) {
    sorties.push_back({i, end, sorties[k].land, sorties[k].land});
  } else {
    sorties[k + 1].begin = i;
  }
  sorties[k].end = i;
  route.legs[i] = {route.viewpoints[i].p};
  if (end < route.viewpoints.size()) route.legs[end] = {route.viewpoints[end].p};
  return ids;
}

}  // namespace

SortieWatch::SortieWatch(double capacity_s, double reserve_s, const BatteryOptions& o,
                         const UavLimits& uav)
    : battery_(capacity_s, o.climb_factor), o_(o), uav_(uav), reserve_s_(reserve_s) {}

void SortieWatch::Begin(int id, const Vec3& land, double t) {
  sortie_ = id;
  land_ = land;
  takeoff_t_ = t;
  checked_ = false;
  returning_ = false;
}

void SortieWatch::Drain(double dt, double t, const Vec3& p, double vz) {
  battery_.Drain(dt, vz);
  if (battery_.empty() && stop_.empty()) {
    dead_ = true;
    stop_ = fmt::format("battery empty in flight at {}, {:.1f} s into sortie {}", Point(p),
                        t - takeoff_t_, sortie_);
  }
}

bool SortieWatch::CheckDue(double t) const {
  return !checked_ || t - last_check_t_ >= 1.0 / o_.check_hz;
}

Vec3 StoppingPoint(const Vec3& p, const Vec3& v, const UavLimits& uav) {
  return p + v * (v.norm() / (2.0 * uav.a_max_m_s2));
}

double StoppingTime(const Vec3& v, const UavLimits& uav) { return v.norm() / uav.a_max_m_s2; }

void SortieWatch::Check(double t, const Vec3& p, double brake_s, const std::vector<Vec3>& path) {
  checked_ = true;
  last_check_t_ = t;
  Plan way;
  way.path = path;
  if (way.path.empty() || (way.path.front() - p).norm() > 0) way.path.insert(way.path.begin(), p);
  const double home_s = brake_s + EstimateFlightTime(way, uav_).total_s;
  const double need = HomeEnergy(home_s, land_.z() - p.z(), o_.climb_factor, o_.home_margin);
  if (MustReturnHome(battery_.energy_s(), need, reserve_s_)) returning_ = true;
}

void SortieWatch::Fail(const std::string& why) {
  if (stop_.empty()) stop_ = why;
}

void SortieWatch::Swap() {
  battery_.Swap();
  returning_ = false;
}

void Flight::DrainBattery() {
  sorties_->Drain(phys_dt_, t_, p_, v_.z());
  if (!homing_ && !sorties_->returning() && sorties_->CheckDue(t_)) {
    // From the stopping point: the UAV brakes before it turns home.
    const Vec3 stop = StoppingPoint(p_, v_, o_.uav);
    sorties_->Check(t_, stop, StoppingTime(v_, o_.uav), legs_.Guide({stop, sorties_->land()}));
  }
}

std::string Flight::BatteryStop() const {
  if (!sorties_->stop().empty()) return sorties_->stop();
  if (sorties_->returning() && !homing_) return "the battery calls the UAV home";
  return "";
}

bool Flight::ReturningHome() const {
  return sorties_ && sorties_->stop().empty() && sorties_->returning() && !homing_;
}

std::string Flight::FlyHome(const Vec3& land) {
  homing_ = true;
  view_settled_ = true;
  const double yaw = yaw_;
  std::string reason = TimeLimit();
  // A way home without progress is searched afresh from where the UAV is, on the live map as
  // it is then (what blocked it included), up to kHomeAttempts times.
  for (int attempt = 0; reason.empty() && attempt < kHomeAttempts; ++attempt) {
    LegState s{land, o_.limits.give_up_after_s,
               PathFollower(legs_.Plan({p_, land}), o_.control.follow)};
    s.last_progress = t_;
    std::string stall;
    for (;;) {
      if (reason = TimeLimit(); !reason.empty()) break;
      if (step_ % ctrl_every_ == 0) {
        if (stall = Control(&s); !stall.empty()) break;
      }
      yaw_goal_ = yaw;
      Step(s.a, yaw);
      if ((p_ - land).norm() <= o_.control.reach_tolerance_m && v_.norm() < kLandingSpeed) {
        homing_ = false;
        return "";
      }
    }
    if (reason.empty() && attempt + 1 == kHomeAttempts) reason = stall;
  }
  homing_ = false;
  return reason;
}

std::optional<SortieRoute> PlanSortieRoute(const Plan& plan, const SimOptions& o, const Vec3& start,
                                           const Route& single, size_t first, size_t end) {
  double capacity = o.battery.capacity_s;
  if (capacity <= 0 && !plan.sorties.empty()) {
    capacity = SortieSetting(plan, "max_flight_s", 0.0);
    if (!(capacity > 0)) {
      throw std::invalid_argument(
          "simulate: the plan has sorties but no settings.sorties.max_flight_s: give "
          "battery.capacity_s");
    }
  }
  if (capacity <= 0) return std::nullopt;
  SortieRoute sr;
  sr.capacity_s = capacity;
  const double reserve =
      o.battery.reserve >= 0 ? o.battery.reserve : SortieSetting(plan, "reserve", kDefaultReserve);
  sr.reserve_s = std::clamp(reserve, 0.0, 1.0) * capacity;
  if (plan.sorties.empty()) {
    sr.route = single;
    sr.sorties.push_back({first, end, start, start});
    return sr;
  }
  if (o.limits.first_viewpoint != 0 || o.limits.max_viewpoints >= 0) {
    throw std::invalid_argument(
        "simulate: first_viewpoint and max_viewpoints do not apply to a plan with sorties");
  }
  std::unordered_map<int, size_t> index;
  for (size_t i = 0; i < plan.viewpoints.size(); ++i) index[plan.viewpoints[i].id] = i;
  Route& route = sr.route;
  route.next_id = single.next_id;
  route.first_replacement_id = single.first_replacement_id;
  for (const Sortie& s : plan.sorties) {
    const size_t begin = route.viewpoints.size();
    AppendSortie(plan, s, index, &route);
    sr.sorties.push_back({begin, route.viewpoints.size(), s.home, s.land});
  }
  // The vehicle takes off where it stands; from elsewhere than the first sortie's home (a
  // resumed run) the leg to its first viewpoint is searched on the live map.
  RouteSortie& front = sr.sorties.front();
  if ((front.home - start).norm() >= kVertexMatch && front.begin < front.end) {
    route.legs[front.begin] = {route.viewpoints[front.begin].p};
  }
  front.home = start;
  return sr;
}

namespace {

// The ids of the skips from index `from` on.
std::vector<int> SkippedSince(const std::vector<Unreachable>& skips, size_t from) {
  std::vector<int> ids;
  for (size_t j = from; j < skips.size(); ++j) ids.push_back(skips[j].viewpoint);
  return ids;
}

}  // namespace

SimResult FlySorties(Flight* flight, SortieRoute sr, const SimOptions& o) {
  Route& route = sr.route;
  std::vector<Unreachable> unreachable;
  const size_t total = route.viewpoints.size();
  flight->SetProgressRange(0, total, &unreachable);
  flight->ExpectRoute(route, 0, total);
  if (o.progress) o.progress(0, total);
  SortieWatch watch(sr.capacity_s, sr.reserve_s, o.battery, o.uav);
  flight->SetSortieWatch(&watch);
  BatteryLog log;
  log.on = true;
  log.capacity_s = sr.capacity_s;
  log.reserve_s = sr.reserve_s;
  log.swap_s = o.battery.swap_s;
  for (size_t k = 0; k < sr.sorties.size(); ++k) {
    size_t end = sr.sorties[k].end;
    if (!flight->StopReason().empty()) {  // the mission has stopped: the rest gets its reason
      FlyViewpoints(flight, &route, sr.sorties[k].begin, &end, 0, &unreachable, o);
      continue;
    }
    SortieRecord rec;
    rec.id = static_cast<int>(log.sorties.size());
    rec.home = sr.sorties[k].home;
    rec.land = sr.sorties[k].land;
    rec.takeoff_t = flight->time();
    const size_t visits0 = flight->visits().size(), skips0 = unreachable.size();
    watch.Begin(rec.id, rec.land, rec.takeoff_t);
    size_t i = FlyViewpoints(flight, &route, sr.sorties[k].begin, &end, 0, &unreachable, o);
    const size_t added = end - sr.sorties[k].end;  // replacements: the later sorties shift
    sr.sorties[k].end = end;
    for (size_t j = k + 1; j < sr.sorties.size(); ++j) {
      sr.sorties[j].begin += added;
      sr.sorties[j].end += added;
    }
    if (flight->ReturningHome() && i < end) {
      rec.returned_early = true;
      ++log.early_returns;
      if (flight->visits().size() == visits0 && unreachable.size() == skips0) {
        // Nothing done on a full battery: the viewpoint is out of reach of one.
        const Viewpoint vp = route.viewpoints[i];
        unreachable.push_back(
            {vp.id, fmt::format("out of reach of one battery: called home before reaching it "
                                "from {}",
                                Point(rec.home))});
        flight->AfterViewpoint(&route, vp, false, i + 1, end);  // no replacements while called home
        ++i;
      }
      rec.deferred = Defer(k, i, &sr);
    }
    if (flight->StopReason().empty()) {
      const std::string why = flight->FlyHome(rec.land);
      rec.landed = why.empty();
      if (!why.empty() && flight->StopReason().empty()) {
        watch.Fail(
            fmt::format("the way home to the landing point {} failed: {}", Point(rec.land), why));
      }
    }
    for (size_t v = visits0; v < flight->visits().size(); ++v) {
      rec.visited.push_back(flight->visits()[v].viewpoint);
    }
    rec.skipped = SkippedSince(unreachable, skips0);
    rec.flight_time_s = flight->time() - rec.takeoff_t;
    rec.energy_used_s = watch.battery().used_s();
    log.sorties.push_back(rec);
    if (rec.landed) watch.Swap();
  }
  log.battery_deaths = watch.dead() ? 1 : 0;
  SimResult r = flight->Finish();
  r.unreachable = std::move(unreachable);
  if (r.stop_reason.empty()) r.stop_reason = watch.stop();
  r.battery = std::move(log);
  return r;
}

}  // namespace sim_internal
}  // namespace asip
