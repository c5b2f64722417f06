// The battery model and the rule for heading home (see battery.h).
#include "sim/battery.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace asip {

nlohmann::ordered_json BatteryOptionsToJson(const BatteryOptions& o) {
  return {{"capacity_s", o.capacity_s},     {"reserve", o.reserve},
          {"climb_factor", o.climb_factor}, {"home_margin", o.home_margin},
          {"check_hz", o.check_hz},         {"swap_s", o.swap_s}};
}

void ValidateBatteryOptions(const BatteryOptions& o) {
  const auto in = [](double x, double lo, double hi) {
    return std::isfinite(x) && x >= lo && x <= hi;
  };
  if (!in(o.capacity_s, 0.0, 1e6) || !in(o.reserve, -1.0, 0.9) || !in(o.climb_factor, 0.0, 10.0) ||
      !in(o.home_margin, 1.0, 10.0) || !in(o.check_hz, 1e-3, 1e3) || !in(o.swap_s, 0.0, 1e5)) {
    throw std::invalid_argument("simulate: battery options out of range");
  }
}

double DrainRate(double vz, bool airborne, double climb_factor) {
  if (!airborne) return 0.0;
  return 1.0 + climb_factor * std::max(0.0, vz);
}

double HomeEnergy(double home_s, double climb_m, double climb_factor, double margin) {
  return margin * (home_s + climb_factor * std::max(0.0, climb_m));
}

bool MustReturnHome(double energy_s, double home_energy_s, double reserve_s) {
  return energy_s < home_energy_s + reserve_s;
}

void RecordBatteryLog(const BatteryLog& log, nlohmann::ordered_json* metrics) {
  nlohmann::ordered_json& m = *metrics;
  const auto point = [](const Vec3& p) { return nlohmann::ordered_json{p.x(), p.y(), p.z()}; };
  nlohmann::ordered_json sorties = nlohmann::ordered_json::array();
  int swaps = 0;
  for (size_t k = 0; k < log.sorties.size(); ++k) {
    const SortieRecord& s = log.sorties[k];
    // A swap between each landing and the next take-off.
    if (s.landed && k + 1 < log.sorties.size()) ++swaps;
    sorties.push_back({{"id", s.id},
                       {"home", point(s.home)},
                       {"land", point(s.land)},
                       {"visited", s.visited},
                       {"skipped", s.skipped},
                       {"deferred", s.deferred},
                       {"takeoff_t", s.takeoff_t},
                       {"flight_time_s", s.flight_time_s},
                       {"energy_used_s", s.energy_used_s},
                       {"returned_early", s.returned_early},
                       {"landed", s.landed}});
  }
  m["sorties_flown"] = log.sorties.size();
  m["early_returns"] = log.early_returns;
  m["battery_deaths"] = log.battery_deaths;
  m["battery"] = {{"capacity_s", log.capacity_s},
                  {"reserve_s", log.reserve_s},
                  {"swap_s", log.swap_s},
                  {"swaps", swaps},
                  {"swap_time_s", swaps * log.swap_s}};
  m["sorties"] = std::move(sorties);
}

BatteryLog BatteryLogFromMetrics(const nlohmann::ordered_json& m) {
  BatteryLog log;
  if (!m.contains("sorties")) return log;
  log.on = true;
  const auto point = [](const nlohmann::ordered_json& a) {
    return Vec3(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>());
  };
  for (const nlohmann::ordered_json& s : m.at("sorties")) {
    SortieRecord r;
    r.id = s.at("id").get<int>();
    r.home = point(s.at("home"));
    r.land = point(s.at("land"));
    r.visited = s.at("visited").get<std::vector<int>>();
    r.skipped = s.at("skipped").get<std::vector<int>>();
    r.deferred = s.at("deferred").get<std::vector<int>>();
    r.takeoff_t = s.at("takeoff_t").get<double>();
    r.flight_time_s = s.at("flight_time_s").get<double>();
    r.energy_used_s = s.at("energy_used_s").get<double>();
    r.returned_early = s.at("returned_early").get<bool>();
    r.landed = s.at("landed").get<bool>();
    log.sorties.push_back(std::move(r));
  }
  log.early_returns = m.value("early_returns", 0);
  log.battery_deaths = m.value("battery_deaths", 0);
  if (m.contains("battery")) {
    const nlohmann::ordered_json& b = m.at("battery");
    log.capacity_s = b.value("capacity_s", 0.0);
    log.reserve_s = b.value("reserve_s", 0.0);
    log.swap_s = b.value("swap_s", 0.0);
  }
  return log;
}

std::string FormatBatteryLog(const BatteryLog& log) {
  double longest = 0.0;
  for (const SortieRecord& s : log.sorties) longest = std::max(longest, s.flight_time_s);
  const auto plural = [](size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
  };
  return fmt::format(
      "{} (the longest {:.1f} s of {:g} s), {}, {}",
      plural(log.sorties.size(), "sortie", "sorties"), longest, log.capacity_s,
      plural(static_cast<size_t>(log.early_returns), "early return", "early returns"),
      plural(static_cast<size_t>(log.battery_deaths), "battery death", "battery deaths"));
}

Battery::Battery(double capacity_s, double climb_factor)
    : capacity_s_(capacity_s), climb_factor_(climb_factor), energy_s_(capacity_s) {
  if (!(capacity_s > 0) || !(climb_factor >= 0)) {
    throw std::invalid_argument("battery: the capacity must be positive, the climb factor >= 0");
  }
}

void Battery::Drain(double dt_s, double vz) {
  energy_s_ = std::max(0.0, energy_s_ - dt_s * DrainRate(vz, true, climb_factor_));
}

}  // namespace asip
