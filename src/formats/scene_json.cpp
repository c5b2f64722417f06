// Scene file reading and writing (see scene_json.h).
#include "formats/scene_json.h"

#include <fmt/format.h>

#include "formats/json_util.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

Polyline2 ReadPoints(const Json& v, const std::string& path) {
  RequireArray(v, path);
  Polyline2 pts;
  for (size_t i = 0; i < v.size(); ++i) pts.push_back(ReadVec2(v[i], IndexPath(path, i)));
  return pts;
}

std::vector<Crack> ReadDefects(const Json& v) {
  RequireArray(v, "defects");
  std::vector<Crack> cracks;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string path = IndexPath("defects", i);
    RequireObject(v[i], path);
    Crack c;
    const std::string pts_path = JoinPath(path, "points");
    const Json& pts = RequireKey(v[i], "points", path);
    RequireArray(pts, pts_path);
    for (size_t k = 0; k < pts.size(); ++k)
      c.points.push_back(ReadVec3(pts[k], IndexPath(pts_path, k)));
    c.width_mm = ReadNumber(RequireKey(v[i], "width_mm", path), JoinPath(path, "width_mm"));
    cracks.push_back(std::move(c));
  }
  return cracks;
}

Scene ParseScene(const Json& j) {
  Scene s;
  RequireObject(j, "(top level)");
  const std::string format = ReadString(RequireKey(j, "format", ""), "format");
  if (format != "asip-scene/1") {
    throw JsonPathError(
        "format", fmt::format("unknown format '{}', expected 'asip-scene/1'", Printable(format)));
  }
  s.wall_height = ReadNumberOr(j, "wall_height", 3.0, "");
  s.boundary = ReadPoints(RequireKey(j, "boundary", ""), "boundary");
  if (j.contains("walls")) {
    const Json& walls = j.at("walls");
    RequireArray(walls, "walls");
    for (size_t i = 0; i < walls.size(); ++i) {
      const std::string path = IndexPath("walls", i);
      const Json& w = walls[i];
      RequireObject(w, path);
      Wall wall;
      wall.points = ReadPoints(RequireKey(w, "points", path), JoinPath(path, "points"));
      if (w.contains("closed")) wall.closed = ReadBool(w.at("closed"), JoinPath(path, "closed"));
      wall.thickness = ReadNumberOr(w, "thickness", 0.2, path);
      if (w.contains("kind")) wall.kind = ReadString(w.at("kind"), JoinPath(path, "kind"));
      s.walls.push_back(std::move(wall));
    }
  }
  if (j.contains("obstacles")) {
    const Json& obs = j.at("obstacles");
    RequireArray(obs, "obstacles");
    for (size_t i = 0; i < obs.size(); ++i) {
      const std::string path = IndexPath("obstacles", i);
      RequireObject(obs[i], path);
      Box b;
      b.min = ReadVec3(RequireKey(obs[i], "min", path), JoinPath(path, "min"));
      b.max = ReadVec3(RequireKey(obs[i], "max", path), JoinPath(path, "max"));
      s.obstacles.push_back(b);
    }
  }
  if (j.contains("start")) {
    s.start = ReadVec3(j.at("start"), "start");
    s.has_start = true;
  }
  if (j.contains("defects")) s.defects = ReadDefects(j.at("defects"));
  if (j.contains("landing_points")) {
    const Json& lp = j.at("landing_points");
    RequireArray(lp, "landing_points");
    for (size_t i = 0; i < lp.size(); ++i)
      s.landing_points.push_back(ReadVec3(lp[i], IndexPath("landing_points", i)));
  }
  return s;
}

}  // namespace

Scene SceneFromJsonText(const std::string& text, const std::string& file,
                        const SceneLimits& limits) {
  const Json j = ParseJson(text, file);
  try {
    Scene s = ParseScene(j);
    ValidateScene(s, limits);
    return s;
  } catch (const JsonPathError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  } catch (const SceneError& e) {
    throw InputError(fmt::format("{}: {}: {}", file, e.path(), e.what()));
  }
}

Scene LoadScene(const std::string& path, const SceneLimits& limits) {
  return SceneFromJsonText(ReadFileText(path), path, limits);
}

std::string SceneToJsonText(const Scene& scene) {
  Json j;
  j["format"] = "asip-scene/1";
  j["wall_height"] = scene.wall_height;
  Json boundary = Json::array();
  for (const Vec2& p : scene.boundary) boundary.push_back(ToJson(p));
  j["boundary"] = boundary;
  Json walls = Json::array();
  for (const Wall& w : scene.walls) {
    Json jw;
    Json pts = Json::array();
    for (const Vec2& p : w.points) pts.push_back(ToJson(p));
    jw["points"] = pts;
    jw["closed"] = w.closed;
    if (!w.closed) jw["thickness"] = w.thickness;
    if (!w.kind.empty()) jw["kind"] = w.kind;
    walls.push_back(jw);
  }
  j["walls"] = walls;
  Json obstacles = Json::array();
  for (const Box& b : scene.obstacles)
    obstacles.push_back({{"min", ToJson(b.min)}, {"max", ToJson(b.max)}});
  j["obstacles"] = obstacles;
  if (scene.has_start) j["start"] = ToJson(scene.start);
  if (!scene.defects.empty()) {
    Json defects = Json::array();
    for (const Crack& c : scene.defects) {
      Json pts = Json::array();
      for (const Vec3& p : c.points) pts.push_back(ToJson(p));
      defects.push_back({{"points", pts}, {"width_mm", c.width_mm}});
    }
    j["defects"] = defects;
  }
  if (!scene.landing_points.empty()) {
    Json landing = Json::array();
    for (const Vec3& p : scene.landing_points) landing.push_back(ToJson(p));
    j["landing_points"] = landing;
  }
  return DumpPretty(j);
}

void SaveScene(const Scene& scene, const std::string& path) {
  WriteFileAtomic(path, SceneToJsonText(scene));
}

}  // namespace asip
