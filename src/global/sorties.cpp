// Splitting a tour into sorties by dynamic programming over its cut points (see sorties.h).
#include "global/sorties.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "world/flight_time.h"

namespace asip {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Stop-mode estimate of flying `path` through `stops` from rest at yaw start_yaw [s].
double EstimateLeg(const std::vector<Vec3>& path, const std::vector<Viewpoint>& stops,
                   double start_yaw, const UavLimits& uav) {
  Plan p;
  p.path = path;
  p.viewpoints = stops;
  FlightTimeOptions o;
  o.start_yaw_rad = start_yaw;
  return EstimateFlightTime(p, uav, o).total_s;
}

// The tour's leg a -> b: the given path, or the straight line where there is none (as the
// plan's own path is assembled).
std::vector<Vec3> TourLeg(const LegPath& leg, const Vec3& a, const Vec3& b) {
  std::vector<Vec3> path = leg(a, b);
  if (path.empty()) path = {a, b};
  return path;
}

// Every leg a sortie may fly, timed once: out from a home to a viewpoint, back from a viewpoint
// to a home (+inf where there is no path), and on from viewpoint k to k + 1 (the last to the
// first closes the tour).
struct LegTimes {
  std::vector<std::vector<double>> out;   // [home][viewpoint]
  std::vector<std::vector<double>> back;  // [home][viewpoint]
  std::vector<double> next;               // [viewpoint]
};

LegTimes TimeLegs(const std::vector<Viewpoint>& vps, const std::vector<Vec3>& homes,
                  const LegPath& leg, const UavLimits& uav) {
  const size_t n = vps.size();
  LegTimes t;
  t.out.assign(homes.size(), std::vector<double>(n, kInf));
  t.back.assign(homes.size(), std::vector<double>(n, kInf));
  for (size_t h = 0; h < homes.size(); ++h) {
    for (size_t k = 0; k < n; ++k) {
      const std::vector<Vec3> out = leg(homes[h], vps[k].p);
      if (!out.empty()) t.out[h][k] = EstimateLeg(out, {vps[k]}, 0.0, uav);
      const std::vector<Vec3> back = leg(vps[k].p, homes[h]);
      if (!back.empty()) t.back[h][k] = EstimateLeg(back, {vps[k]}, vps[k].yaw, uav);
    }
  }
  t.next.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const Viewpoint& a = vps[k];
    const Viewpoint& b = vps[(k + 1) % n];
    t.next[k] = EstimateLeg(TourLeg(leg, a.p, b.p), {a, b}, a.yaw, uav);
  }
  return t;
}

// Throws unless every viewpoint fits a sortie of its own.
void CheckRoundTrips(const std::vector<Viewpoint>& vps, const LegTimes& t, size_t n_homes,
                     const SortieOptions& o) {
  const double budget = SortieBudget(o);
  for (size_t k = 0; k < vps.size(); ++k) {
    double best = kInf;
    for (size_t h = 0; h < n_homes; ++h) {
      for (size_t h2 = 0; h2 < n_homes; ++h2) best = std::min(best, t.out[h][k] + t.back[h2][k]);
    }
    if (best <= budget) continue;
    const Vec3& p = vps[k].p;
    const std::string from =
        n_homes == 1 ? "from the take-off point" : "from the nearest landing point";
    const std::string takes =
        std::isfinite(best) ? fmt::format("takes {:.1f} s", best) : std::string("has no path");
    throw SortieError(fmt::format(
        "viewpoint {} at ({:.2f}, {:.2f}, {:.2f}): its round trip {} {}, more than the {:.1f} s "
        "a sortie may fly ({:g} s less the {:g} % reserve)",
        vps[k].id, p.x(), p.y(), p.z(), from, takes, budget, o.max_flight_s, 100 * o.reserve));
  }
}

// A sortie of the DP: tour positions [first, last] from home to land.
struct Cut {
  int first = 0, last = 0, home = 0, land = 0;
};

// The least-time split of the tour rotated to start at position r; empty when none fits.
std::vector<Cut> SplitRotation(const LegTimes& t, size_t n, size_t n_homes, size_t r, double budget,
                               double* total) {
  auto at = [&](size_t m) { return (r + m) % n; };
  std::vector<double> prefix(n, 0.0);  // prefix[m]: tour time from position 0 to m
  for (size_t m = 1; m < n; ++m) prefix[m] = prefix[m - 1] + t.next[at(m - 1)];
  // best[j * H + h]: least time to fly positions [0, j) and be down at home h.
  const size_t H = n_homes;
  std::vector<double> best((n + 1) * H, kInf);
  std::vector<Cut> from((n + 1) * H);
  best[0] = 0.0;
  for (size_t j = 1; j <= n; ++j) {
    const size_t last = at(j - 1);
    for (size_t i = j; i-- > 0;) {
      const double inner = prefix[j - 1] - prefix[i];
      if (inner > budget) break;
      for (size_t h = 0; h < H; ++h) {
        const double so_far = best[i * H + h];
        const double out = t.out[h][at(i)];
        if (!std::isfinite(so_far) || out + inner > budget) continue;
        for (size_t h2 = 0; h2 < H; ++h2) {
          const double cost = out + inner + t.back[h2][last];
          if (cost > budget || so_far + cost >= best[j * H + h2]) continue;
          best[j * H + h2] = so_far + cost;
          from[j * H + h2] = {static_cast<int>(i), static_cast<int>(j - 1), static_cast<int>(h),
                              static_cast<int>(h2)};
        }
      }
    }
  }
  size_t land = 0;
  for (size_t h = 1; h < H; ++h) {
    if (best[n * H + h] < best[n * H + land]) land = h;
  }
  *total = best[n * H + land];
  std::vector<Cut> cuts;
  if (!std::isfinite(*total)) return cuts;
  for (size_t j = n, h = land; j > 0;) {
    const Cut c = from[j * H + h];
    cuts.push_back(c);
    j = static_cast<size_t>(c.first);
    h = static_cast<size_t>(c.home);
  }
  std::reverse(cuts.begin(), cuts.end());
  return cuts;
}

// The sortie of tour positions [c.first, c.last] of the rotation r, its path and its estimate.
Sortie MakeSortie(const std::vector<Viewpoint>& vps, const std::vector<Vec3>& homes,
                  const LegPath& leg, const UavLimits& uav, size_t r, const Cut& c, int id) {
  const size_t n = vps.size();
  Sortie s;
  s.id = id;
  s.home = homes[static_cast<size_t>(c.home)];
  s.land = homes[static_cast<size_t>(c.land)];
  std::vector<Viewpoint> stops;
  Vec3 at = s.home;
  for (int m = c.first; m <= c.last; ++m) {
    const Viewpoint& v = vps[(r + static_cast<size_t>(m)) % n];
    const std::vector<Vec3> piece = m == c.first ? leg(at, v.p) : TourLeg(leg, at, v.p);
    s.path.insert(s.path.end(), s.path.empty() ? piece.begin() : piece.begin() + 1, piece.end());
    s.viewpoints.push_back(v.id);
    stops.push_back(v);
    at = v.p;
  }
  const std::vector<Vec3> home = leg(at, s.land);
  s.path.insert(s.path.end(), home.begin() + 1, home.end());
  s.flight_time_s = EstimateLeg(s.path, stops, 0.0, uav);
  return s;
}

}  // namespace

double SortieBudget(const SortieOptions& options) {
  return options.max_flight_s * (1.0 - options.reserve);
}

SortieSplit SplitIntoSorties(const Plan& plan, const std::vector<Vec3>& homes, const LegPath& leg,
                             const UavLimits& uav, const SortieOptions& options) {
  if (!(options.max_flight_s > 0) || !(options.reserve >= 0 && options.reserve <= 0.9) ||
      options.max_rotations < 1 || homes.empty()) {
    throw std::invalid_argument(
        fmt::format("sorties: max_flight_s ({:g}) must be positive, reserve ({:g}) in [0, 0.9], "
                    "max_rotations ({}) at least 1, and a take-off point given",
                    options.max_flight_s, options.reserve, options.max_rotations));
  }
  const std::vector<Viewpoint>& vps = plan.viewpoints;
  const size_t n = vps.size();
  SortieSplit split;
  if (n == 0) return split;
  const LegTimes t = TimeLegs(vps, homes, leg, uav);
  CheckRoundTrips(vps, t, homes.size(), options);
  split.single_s = t.out[0][0];
  for (size_t k = 0; k + 1 < n; ++k) split.single_s += t.next[k];
  const double budget = SortieBudget(options);
  const size_t rotations = std::min(n, static_cast<size_t>(options.max_rotations));
  // The tour as planned, then (with options.reverse) flown backwards; the first best is kept.
  std::vector<Viewpoint> backwards(vps.rbegin(), vps.rend());
  std::vector<Cut> best_cuts;
  double best_total = kInf;
  for (int pass = 0; pass < (options.reverse ? 2 : 1); ++pass) {
    const LegTimes back_t = pass == 0 ? LegTimes{} : TimeLegs(backwards, homes, leg, uav);
    const LegTimes& times = pass == 0 ? t : back_t;
    for (size_t q = 0; q < rotations; ++q) {
      const size_t r = q * n / rotations;
      double total = kInf;
      std::vector<Cut> cuts = SplitRotation(times, n, homes.size(), r, budget, &total);
      if (total < best_total - 1e-9) {
        best_total = total;
        best_cuts = std::move(cuts);
        split.rotation = static_cast<int>(r);
        split.reversed = pass == 1;
      }
    }
    split.rotations_tried += static_cast<int>(rotations);
  }
  const std::vector<Viewpoint>& tour = split.reversed ? backwards : vps;
  if (best_cuts.empty()) {
    throw SortieError(fmt::format(
        "no split into sorties of at most {:.1f} s lands at reachable landing points", budget));
  }
  for (const Cut& c : best_cuts) {
    split.sorties.push_back(MakeSortie(tour, homes, leg, uav, static_cast<size_t>(split.rotation),
                                       c, static_cast<int>(split.sorties.size())));
    split.total_s += split.sorties.back().flight_time_s;
    split.max_sortie_s = std::max(split.max_sortie_s, split.sorties.back().flight_time_s);
  }
  return split;
}

nlohmann::ordered_json SortieMetrics(const SortieSplit& split, const SortieOptions& options) {
  return {{"count", static_cast<int>(split.sorties.size())},
          {"flight_time_s", split.total_s},
          {"single_flight_time_s", split.single_s},
          {"ratio", split.single_s > 0 ? split.total_s / split.single_s : 0.0},
          {"max_sortie_s", split.max_sortie_s},
          {"budget_s", SortieBudget(options)},
          {"rotation", split.rotation},
          {"reversed", split.reversed},
          {"rotations_tried", split.rotations_tried}};
}

std::string FormatSortieRecord(const nlohmann::ordered_json& r) {
  const auto num = [&](const char* key) { return r.at(key).get<double>(); };
  return fmt::format(
      "{} sorties of at most {:.1f} s (the longest {:.1f} s): {:.1f} s in all, {:.2f} x the "
      "single flight ({:.1f} s)\n",
      r.at("count").get<int>(), num("budget_s"), num("max_sortie_s"), num("flight_time_s"),
      num("ratio"), num("single_flight_time_s"));
}

nlohmann::ordered_json SortieOptionsToJson(const SortieOptions& options) {
  return {{"max_flight_s", options.max_flight_s},
          {"reserve", options.reserve},
          {"max_rotations", options.max_rotations},
          {"reverse", options.reverse}};
}

}  // namespace asip
