// CSV export of plans and runs (see export_csv.h).
#include "formats/export_csv.h"

#include <fmt/format.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <sstream>

#include "common/error.h"

namespace asip {
namespace {

std::string GeoColumns(const GeographicLib::LocalCartesian* lc, const GeoOrigin& o, const Vec3& p,
                       double yaw) {
  if (!lc) return "";
  double lat, lon, h;
  lc->Reverse(p.x(), p.y(), p.z(), lat, lon, h);
  return fmt::format(",{:.9f},{:.9f},{:.3f},{:.2f}", lat, lon, h - o.alt_m, YawToHeadingDeg(yaw));
}

}  // namespace

double YawToHeadingDeg(double yaw) {
  double h = std::fmod(90.0 - RadToDeg(yaw), 360.0);
  if (h < 0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return h + 0.0;
}

GeoOrigin ParseGeoOrigin(const std::string& text, const std::string& name) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != item.size() || !std::isfinite(x)) {
      throw InputError(fmt::format("{}: '{}' is not a number", name, item));
    }
    v.push_back(x);
  }
  if (v.size() != 3) {
    throw InputError(fmt::format("{}: expected LAT,LON,ALT, got '{}'", name, text));
  }
  if (std::abs(v[0]) > 90)
    throw InputError(fmt::format("{}: latitude {} is outside [-90, 90]", name, v[0]));
  if (std::abs(v[1]) > 180)
    throw InputError(fmt::format("{}: longitude {} is outside [-180, 180]", name, v[1]));
  return {v[0], v[1], v[2]};
}

std::string PlanToCsv(const Plan& plan, const std::optional<GeoOrigin>& origin) {
  std::optional<GeographicLib::LocalCartesian> lc;
  if (origin) lc.emplace(origin->lat_deg, origin->lon_deg, origin->alt_m);
  std::string s = origin ? "id,x,y,z,yaw,lat,lon,alt_rel,heading_deg\n" : "id,x,y,z,yaw\n";
  for (const Viewpoint& v : plan.viewpoints) {
    s += fmt::format("{},{:.3f},{:.3f},{:.3f},{:.6f}{}\n", v.id, v.p.x(), v.p.y(), v.p.z(), v.yaw,
                     GeoColumns(lc ? &*lc : nullptr, origin.value_or(GeoOrigin{}), v.p, v.yaw));
  }
  return s;
}

std::string RunToCsv(const Run& run, const std::optional<GeoOrigin>& origin) {
  std::optional<GeographicLib::LocalCartesian> lc;
  if (origin) lc.emplace(origin->lat_deg, origin->lon_deg, origin->alt_m);
  std::string s = origin ? "t,x,y,z,yaw,lat,lon,alt_rel,heading_deg\n" : "t,x,y,z,yaw\n";
  for (const TrajectorySample& t : run.trajectory) {
    s +=
        fmt::format("{:.3f},{:.3f},{:.3f},{:.3f},{:.6f}{}\n", t.t, t.p.x(), t.p.y(), t.p.z(), t.yaw,
                    GeoColumns(lc ? &*lc : nullptr, origin.value_or(GeoOrigin{}), t.p, t.yaw));
  }
  return s;
}

}  // namespace asip
