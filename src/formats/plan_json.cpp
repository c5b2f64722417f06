// Plan and run files (see plan_json.h).
#include "formats/plan_json.h"

#include <fmt/format.h>

#include <algorithm>

#include "formats/json_util.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

void CheckFormat(const Json& j, const std::string& prefix, const char* expected) {
  RequireObject(j, prefix.empty() ? "(top level)" : prefix);
  const std::string fpath = JoinPath(prefix, "format");
  const std::string format = ReadString(RequireKey(j, "format", prefix), fpath);
  if (format != expected) {
    throw JsonPathError(
        fpath, fmt::format("unknown format '{}', expected '{}'", Printable(format), expected));
  }
}

Json OptionalObject(const Json& j, const char* key, const std::string& prefix) {
  if (!j.contains(key)) return Json::object();
  RequireObject(j.at(key), JoinPath(prefix, key));
  return j.at(key);
}

std::vector<Vec3> ReadPoints(const Json& v, const std::string& path) {
  RequireArray(v, path);
  std::vector<Vec3> pts;
  for (size_t i = 0; i < v.size(); ++i) pts.push_back(ReadVec3(v[i], IndexPath(path, i)));
  return pts;
}

// The optional `sorties` array (docs/spec.md section 10.2); viewpoint ids must be the plan's.
std::vector<Sortie> ReadSorties(const Json& j, const std::string& spath, const Plan& plan) {
  RequireArray(j, spath);
  std::vector<bool> known;
  for (const Viewpoint& v : plan.viewpoints) {
    if (v.id >= 0) known.resize(std::max(known.size(), static_cast<size_t>(v.id) + 1), false);
    if (v.id >= 0) known[static_cast<size_t>(v.id)] = true;
  }
  std::vector<Sortie> sorties;
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string path = IndexPath(spath, i);
    const Json& s = j[i];
    RequireObject(s, path);
    Sortie out;
    out.id = s.contains("id") ? ReadInt(s.at("id"), JoinPath(path, "id")) : static_cast<int>(i);
    out.home = ReadVec3(RequireKey(s, "home", path), JoinPath(path, "home"));
    out.land = ReadVec3(RequireKey(s, "land", path), JoinPath(path, "land"));
    const std::string vp = JoinPath(path, "viewpoints");
    const Json& ids = RequireKey(s, "viewpoints", path);
    RequireArray(ids, vp);
    for (size_t k = 0; k < ids.size(); ++k) {
      const int id = ReadInt(ids[k], IndexPath(vp, k));
      if (id < 0 || static_cast<size_t>(id) >= known.size() || !known[static_cast<size_t>(id)]) {
        throw JsonPathError(IndexPath(vp, k), fmt::format("no viewpoint has id {}", id));
      }
      out.viewpoints.push_back(id);
    }
    if (s.contains("path")) out.path = ReadPoints(s.at("path"), JoinPath(path, "path"));
    out.flight_time_s = ReadNumberOr(s, "flight_time_s", 0.0, path);
    sorties.push_back(std::move(out));
  }
  return sorties;
}

Json SortiesToJson(const std::vector<Sortie>& sorties) {
  Json out = Json::array();
  for (const Sortie& s : sorties) {
    Json path = Json::array();
    for (const Vec3& p : s.path) path.push_back(ToJson(p));
    out.push_back({{"id", s.id},
                   {"home", ToJson(s.home)},
                   {"land", ToJson(s.land)},
                   {"viewpoints", s.viewpoints},
                   {"flight_time_s", s.flight_time_s},
                   {"path", path}});
  }
  return out;
}

}  // namespace

Plan PlanFromJson(const Json& j, const std::string& prefix) {
  CheckFormat(j, prefix, "asip-plan/1");
  Plan plan;
  if (j.contains("method")) plan.method = ReadString(j.at("method"), JoinPath(prefix, "method"));
  plan.settings = OptionalObject(j, "settings", prefix);
  plan.metrics = OptionalObject(j, "metrics", prefix);
  const std::string vpath = JoinPath(prefix, "viewpoints");
  const Json& vps = RequireKey(j, "viewpoints", prefix);
  RequireArray(vps, vpath);
  for (size_t i = 0; i < vps.size(); ++i) {
    const std::string path = IndexPath(vpath, i);
    RequireObject(vps[i], path);
    Viewpoint v;
    v.id = vps[i].contains("id") ? ReadInt(vps[i].at("id"), JoinPath(path, "id"))
                                 : static_cast<int>(i);
    if (vps[i].contains("segment"))
      v.segment = ReadInt(vps[i].at("segment"), JoinPath(path, "segment"));
    if (vps[i].contains("cluster"))
      v.cluster = ReadInt(vps[i].at("cluster"), JoinPath(path, "cluster"));
    v.p = ReadVec3(RequireKey(vps[i], "p", path), JoinPath(path, "p"));
    v.yaw = ReadNumber(RequireKey(vps[i], "yaw", path), JoinPath(path, "yaw"));
    v.pitch = ReadNumberOr(vps[i], "pitch", 0.0, path);
    plan.viewpoints.push_back(v);
  }
  if (j.contains("path")) {
    const std::string ppath = JoinPath(prefix, "path");
    RequireArray(j.at("path"), ppath);
    for (size_t i = 0; i < j.at("path").size(); ++i) {
      plan.path.push_back(ReadVec3(j.at("path")[i], IndexPath(ppath, i)));
    }
  }
  if (j.contains("segments")) {
    const std::string spath = JoinPath(prefix, "segments");
    RequireArray(j.at("segments"), spath);
    for (size_t i = 0; i < j.at("segments").size(); ++i) {
      const Json& s = j.at("segments")[i];
      const std::string path = IndexPath(spath, i);
      RequireObject(s, path);
      SegmentInfo info;
      info.id = s.contains("id") ? ReadInt(s.at("id"), JoinPath(path, "id")) : static_cast<int>(i);
      if (s.contains("normal")) info.normal = ReadVec2(s.at("normal"), JoinPath(path, "normal"));
      info.length_m = ReadNumberOr(s, "length_m", 0.0, path);
      plan.segments.push_back(info);
    }
  }
  if (j.contains("clusters")) {
    const std::string cpath = JoinPath(prefix, "clusters");
    RequireArray(j.at("clusters"), cpath);
    for (size_t i = 0; i < j.at("clusters").size(); ++i) {
      const Json& c = j.at("clusters")[i];
      const std::string path = IndexPath(cpath, i);
      RequireObject(c, path);
      ClusterInfo info;
      info.id = c.contains("id") ? ReadInt(c.at("id"), JoinPath(path, "id")) : static_cast<int>(i);
      if (c.contains("segment")) info.segment = ReadInt(c.at("segment"), JoinPath(path, "segment"));
      if (c.contains("viewpoints")) {
        const std::string vp = JoinPath(path, "viewpoints");
        RequireArray(c.at("viewpoints"), vp);
        for (size_t k = 0; k < c.at("viewpoints").size(); ++k) {
          info.viewpoints.push_back(ReadInt(c.at("viewpoints")[k], IndexPath(vp, k)));
        }
      }
      plan.clusters.push_back(info);
    }
  }
  if (j.contains("sorties")) {
    plan.sorties = ReadSorties(j.at("sorties"), JoinPath(prefix, "sorties"), plan);
  }
  return plan;
}

Json PlanToJson(const Plan& plan) {
  Json j;
  j["format"] = "asip-plan/1";
  j["method"] = plan.method;
  j["settings"] = plan.settings;
  Json segs = Json::array();
  for (const auto& s : plan.segments) {
    segs.push_back({{"id", s.id}, {"normal", ToJson(s.normal)}, {"length_m", s.length_m}});
  }
  j["segments"] = segs;
  Json clusters = Json::array();
  for (const auto& c : plan.clusters) {
    clusters.push_back({{"id", c.id}, {"segment", c.segment}, {"viewpoints", c.viewpoints}});
  }
  j["clusters"] = clusters;
  Json vps = Json::array();
  for (const auto& v : plan.viewpoints) {
    Json jv = {{"id", v.id},
               {"segment", v.segment},
               {"cluster", v.cluster},
               {"p", ToJson(v.p)},
               {"yaw", v.yaw}};
    if (v.pitch != 0.0) jv["pitch"] = v.pitch;
    vps.push_back(jv);
  }
  j["viewpoints"] = vps;
  Json path = Json::array();
  for (const Vec3& p : plan.path) path.push_back(ToJson(p));
  j["path"] = path;
  if (!plan.sorties.empty()) j["sorties"] = SortiesToJson(plan.sorties);
  j["metrics"] = plan.metrics;
  return j;
}

Run RunFromJson(const Json& j) {
  CheckFormat(j, "", "asip-run/1");
  Run run;
  run.settings = OptionalObject(j, "settings", "");
  run.metrics = OptionalObject(j, "metrics", "");
  if (j.contains("plan")) run.plan = PlanFromJson(j.at("plan"), "plan");
  const Json& traj = RequireKey(j, "trajectory", "");
  RequireArray(traj, "trajectory");
  for (size_t i = 0; i < traj.size(); ++i) {
    const std::string path = IndexPath("trajectory", i);
    RequireObject(traj[i], path);
    TrajectorySample s;
    s.t = ReadNumber(RequireKey(traj[i], "t", path), JoinPath(path, "t"));
    s.p = ReadVec3(RequireKey(traj[i], "p", path), JoinPath(path, "p"));
    if (traj[i].contains("v")) s.v = ReadVec3(traj[i].at("v"), JoinPath(path, "v"));
    s.yaw = ReadNumber(RequireKey(traj[i], "yaw", path), JoinPath(path, "yaw"));
    if (!run.trajectory.empty() && s.t < run.trajectory.back().t) {
      throw JsonPathError(JoinPath(path, "t"), "time goes backwards");
    }
    run.trajectory.push_back(s);
  }
  if (j.contains("visits")) {
    RequireArray(j.at("visits"), "visits");
    for (size_t i = 0; i < j.at("visits").size(); ++i) {
      const std::string path = IndexPath("visits", i);
      const Json& v = j.at("visits")[i];
      RequireObject(v, path);
      run.visits.push_back({ReadInt(RequireKey(v, "viewpoint", path), JoinPath(path, "viewpoint")),
                            ReadNumber(RequireKey(v, "t", path), JoinPath(path, "t")),
                            ReadNumber(RequireKey(v, "yaw", path), JoinPath(path, "yaw"))});
    }
  }
  return run;
}

Json RunToJson(const Run& run) {
  Json j;
  j["format"] = "asip-run/1";
  j["settings"] = run.settings;
  if (run.plan) j["plan"] = PlanToJson(*run.plan);
  Json traj = Json::array();
  for (const auto& s : run.trajectory) {
    traj.push_back({{"t", s.t}, {"p", ToJson(s.p)}, {"v", ToJson(s.v)}, {"yaw", s.yaw}});
  }
  j["trajectory"] = traj;
  Json visits = Json::array();
  for (const auto& v : run.visits)
    visits.push_back({{"viewpoint", v.viewpoint}, {"t", v.t}, {"yaw", v.yaw}});
  j["visits"] = visits;
  j["metrics"] = run.metrics;
  return j;
}

PlanOrRun PlanOrRunFromJsonText(const std::string& text, const std::string& path) {
  const Json j = ParseJson(text, path);
  try {
    if (j.is_object() && j.contains("format") && j.at("format") == "asip-run/1") {
      return RunFromJson(j);
    }
    if (j.is_object() && j.contains("format") && j.at("format").is_string() &&
        j.at("format") != "asip-plan/1") {
      throw JsonPathError("format", fmt::format("unknown format '{}', expected 'asip-plan/1' "
                                                "or 'asip-run/1'",
                                                Printable(j.at("format").get<std::string>())));
    }
    return PlanFromJson(j);
  } catch (const JsonPathError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
}

PlanOrRun LoadPlanOrRun(const std::string& path) {
  return PlanOrRunFromJsonText(ReadFileText(path), path);
}

Plan LoadPlan(const std::string& path) {
  PlanOrRun pr = LoadPlanOrRun(path);
  if (auto* plan = std::get_if<Plan>(&pr)) return std::move(*plan);
  throw InputError(fmt::format("{}: format: a run file, expected a plan (asip-plan/1)", path));
}

Run LoadRun(const std::string& path) {
  PlanOrRun pr = LoadPlanOrRun(path);
  if (auto* run = std::get_if<Run>(&pr)) return std::move(*run);
  throw InputError(fmt::format("{}: format: a plan file, expected a run (asip-run/1)", path));
}

void SavePlan(const Plan& plan, const std::string& path) {
  WriteFileAtomic(path, DumpPretty(PlanToJson(plan)));
}

void SaveRun(const Run& run, const std::string& path) {
  WriteFileAtomic(path, DumpPretty(RunToJson(run)));
}

}  // namespace asip
