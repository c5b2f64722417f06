// QGroundControl .plan export and read-back (see export_qgc.h).
#include "formats/export_qgc.h"

#include <fmt/format.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "formats/json_util.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

constexpr int kTakeoff = 22;     // MAV_CMD_NAV_TAKEOFF
constexpr int kWaypoint = 16;    // MAV_CMD_NAV_WAYPOINT
constexpr int kLand = 21;        // MAV_CMD_NAV_LAND
constexpr int kFrameRelAlt = 3;  // MAV_FRAME_GLOBAL_RELATIVE_ALT

struct Point {
  int command;
  Vec3 p;
  std::optional<double> yaw;
  double hold_s;
};

class Writer {
 public:
  Writer(const GeoOrigin& origin, const QgcExportOptions& o)
      : origin_(origin), o_(o), lc_(origin.lat_deg, origin.lon_deg, origin.alt_m) {}

  std::string Write(const std::vector<Point>& points) const {
    Json items = Json::array();
    int jump = 1;
    for (const Point& q : points) {
      double lat, lon, h;
      lc_.Reverse(q.p.x(), q.p.y(), q.p.z(), lat, lon, h);
      const double alt = h - origin_.alt_m;
      Json params = Json::array();
      if (q.command == kTakeoff || q.command == kLand) {
        params = {0.0, 0.0, 0.0, nullptr, lat, lon, alt};
      } else {
        params = {q.hold_s,
                  o_.acceptance_radius_m,
                  o_.pass_radius_m,
                  q.yaw ? Json(YawToHeadingDeg(*q.yaw)) : Json(nullptr),
                  lat,
                  lon,
                  alt};
      }
      Json item;
      item["AMSLAltAboveTerrain"] = nullptr;
      item["Altitude"] = alt;
      item["AltitudeMode"] = 1;
      item["autoContinue"] = true;
      item["command"] = q.command;
      item["doJumpId"] = jump++;
      item["frame"] = kFrameRelAlt;
      item["params"] = params;
      item["type"] = "SimpleItem";
      items.push_back(item);
    }
    Json mission;
    mission["cruiseSpeed"] = o_.cruise_speed_mps;
    mission["firmwareType"] = 12;  // PX4
    mission["globalPlanAltitudeMode"] = 1;
    mission["hoverSpeed"] = o_.cruise_speed_mps;
    mission["items"] = items;
    mission["plannedHomePosition"] = {origin_.lat_deg, origin_.lon_deg, origin_.alt_m};
    mission["vehicleType"] = 2;  // quadrotor
    mission["version"] = 2;
    Json j;
    j["fileType"] = "Plan";
    j["geoFence"] = {{"circles", Json::array()}, {"polygons", Json::array()}, {"version", 2}};
    j["groundStation"] = "asip";
    j["mission"] = mission;
    j["rallyPoints"] = {{"points", Json::array()}, {"version", 2}};
    j["version"] = 1;
    return DumpPretty(j);
  }

 private:
  GeoOrigin origin_;
  QgcExportOptions o_;
  GeographicLib::LocalCartesian lc_;
};

// The mission items of a plan: take-off at the path's start, then the path's points.
std::vector<Point> PlanPoints(const Plan& plan, const QgcExportOptions& o) {
  std::vector<Point> pts;
  const auto& vps = plan.viewpoints;
  size_t k = 0;
  for (size_t i = 0; i < plan.path.size(); ++i) {
    const Vec3& p = plan.path[i];
    if (i == 0) {
      pts.push_back({kTakeoff, p, std::nullopt, 0.0});
      // The start may coincide with the first viewpoint: it is then visited after take-off.
    }
    if (k < vps.size() && (vps[k].p - p).norm() < 1e-3) {
      pts.push_back({kWaypoint, p, vps[k].yaw, o.hold_s});
      ++k;
    } else if (i > 0) {
      pts.push_back({kWaypoint, p, std::nullopt, 0.0});
    }
  }
  if (k < vps.size()) {  // no path, or one that does not pass the viewpoints: straight lines
    pts.clear();
    if (!plan.path.empty()) pts.push_back({kTakeoff, plan.path.front(), std::nullopt, 0.0});
    for (const Viewpoint& v : vps) {
      if (pts.empty()) pts.push_back({kTakeoff, v.p, std::nullopt, 0.0});
      pts.push_back({kWaypoint, v.p, v.yaw, o.hold_s});
    }
  }
  return pts;
}

}  // namespace

std::string PlanToQgc(const Plan& plan, const GeoOrigin& origin, const QgcExportOptions& o) {
  return Writer(origin, o).Write(PlanPoints(plan, o));
}

std::vector<std::string> SortiesToQgc(const Plan& plan, const GeoOrigin& origin,
                                      const QgcExportOptions& o) {
  std::map<int, const Viewpoint*> by_id;
  for (const Viewpoint& v : plan.viewpoints) by_id[v.id] = &v;
  std::vector<std::string> out;
  for (const Sortie& s : plan.sorties) {
    Plan one;
    one.path = s.path;
    if (one.path.empty()) one.path = {s.home};
    for (int id : s.viewpoints) one.viewpoints.push_back(*by_id.at(id));
    std::vector<Point> pts = PlanPoints(one, o);
    if (pts.back().command == kWaypoint && (pts.back().p - s.land).norm() < 1e-3) pts.pop_back();
    pts.push_back({kLand, s.land, std::nullopt, 0.0});
    out.push_back(Writer(origin, o).Write(pts));
  }
  return out;
}

std::string SortieFileName(const std::string& path, int k) {
  const std::filesystem::path p(path);
  const std::string name =
      fmt::format("{}-sortie-{}{}", p.stem().string(), k + 1, p.extension().string());
  return (p.parent_path() / name).string();
}

std::string RunToQgc(const Run& run, const GeoOrigin& origin, const QgcExportOptions& o) {
  std::vector<Point> pts;
  const auto& tr = run.trajectory;
  for (size_t i = 0; i < tr.size(); ++i) {
    if (i == 0) {
      pts.push_back({kTakeoff, tr[i].p, std::nullopt, 0.0});
      continue;
    }
    const bool last = i + 1 == tr.size();
    if (last || (tr[i].p - pts.back().p).norm() >= o.run_spacing_m) {
      pts.push_back({kWaypoint, tr[i].p, tr[i].yaw, 0.0});
    }
  }
  return Writer(origin, o).Write(pts);
}

std::vector<QgcItem> ReadQgcPlan(const std::string& text, const std::string& file) {
  const Json j = ParseJson(text, file);
  std::vector<QgcItem> out;
  try {
    RequireObject(j, "(top level)");
    if (ReadString(RequireKey(j, "fileType", ""), "fileType") != "Plan") {
      throw JsonPathError("fileType", "expected \"Plan\"");
    }
    const Json& mission = RequireKey(j, "mission", "");
    const Json& home = RequireKey(mission, "plannedHomePosition", "mission");
    const Vec3 h = ReadVec3(home, "mission.plannedHomePosition");
    const GeographicLib::LocalCartesian lc(h.x(), h.y(), h.z());
    const Json& items = RequireKey(mission, "items", "mission");
    RequireArray(items, "mission.items");
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string path = IndexPath("mission.items", i);
      const Json& it = items[i];
      RequireObject(it, path);
      QgcItem q;
      q.command = ReadInt(RequireKey(it, "command", path), JoinPath(path, "command"));
      const Json& params = RequireKey(it, "params", path);
      RequireArray(params, JoinPath(path, "params"));
      if (params.size() != 7) throw JsonPathError(JoinPath(path, "params"), "expected 7 values");
      const std::string pp = JoinPath(path, "params");
      const double lat = ReadNumber(params[4], IndexPath(pp, 4));
      const double lon = ReadNumber(params[5], IndexPath(pp, 5));
      const double alt = ReadNumber(params[6], IndexPath(pp, 6));
      double x, y, z;
      lc.Forward(lat, lon, h.z() + alt, x, y, z);
      q.p = Vec3(x, y, z);
      if (!params[3].is_null()) {
        q.has_yaw = true;
        q.yaw = WrapAngle(DegToRad(90.0 - ReadNumber(params[3], IndexPath(pp, 3))));
      }
      out.push_back(q);
    }
  } catch (const JsonPathError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
  return out;
}

}  // namespace asip
