// Planning options from JSON (see plan_options_json.h).
#include "io/plan_options_json.h"

#include <fmt/format.h>

#include "io/json_util.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

// Reads j[key] into *out when present, within [lo, hi].
template <typename T>
void Read(const Json& j, const std::string& path, const char* key, double lo, double hi, T* out) {
  if (!j.is_object() || !j.contains(key)) return;
  const std::string p = JoinPath(path, key);
  const Json& v = j.at(key);
  if constexpr (std::is_same_v<T, bool>) {
    *out = ReadBool(v, p);
  } else {
    const double x = std::is_integral_v<T> ? static_cast<double>(ReadInt(v, p)) : ReadNumber(v, p);
    if (x < lo || x > hi) throw JsonPathError(p, fmt::format("{} is outside [{}, {}]", x, lo, hi));
    *out = static_cast<T>(x);
  }
}

const Json& Section(const Json& j, const std::string& path, const char* key) {
  static const Json kEmpty = Json::object();
  if (!j.contains(key)) return kEmpty;
  RequireObject(j.at(key), JoinPath(path, key));
  return j.at(key);
}

}  // namespace

GlobalPlanOptions PlanOptionsFromJson(const Json& j, const std::string& file,
                                      GlobalPlanOptions o) {
  try {
    RequireObject(j, "(top level)");
    if (j.contains("camera")) {
      try {
        o.common.camera = CameraFromJson(nlohmann::json(j.at("camera")), o.common.camera);
      } catch (const std::runtime_error& e) {
        throw JsonPathError("camera", e.what());
      }
    }
    Read(j, "", "cell_size_m", 0.01, 1.0, &o.common.cell_size_m);
    const Json& uav = Section(j, "", "uav");
    Read(uav, "uav", "radius_m", 0.01, 5.0, &o.common.travel.uav_radius_m);
    Read(uav, "uav", "margin_m", 0.0, 5.0, &o.common.travel.margin_m);
    o.asip.viewpoints.uav_radius_m = o.common.travel.uav_radius_m;
    for (const char* method : {"asip", "flat"}) {
      const Json& a = Section(j, "", method);
      const std::string p = method;
      AsipOptions& s = o.asip;
      const Json& seg = Section(a, p, "segmentation");
      Read(seg, p + ".segmentation", "smoothness_deg", 0.1, 180.0, &s.segmentation.smoothness_deg);
      Read(seg, p + ".segmentation", "curvature_max_per_m", 0.0, 1e6, &s.segmentation.curvature_max_per_m);
      const Json& vp = Section(a, p, "viewpoints");
      const std::string vpp = p + ".viewpoints";
      Read(vp, vpp, "standoff_m", 0.1, 100.0, &s.viewpoints.standoff_m);
      Read(vp, vpp, "min_standoff_m", 0.1, 100.0, &s.viewpoints.min_standoff_m);
      Read(vp, vpp, "overlap", 0.0, 0.9, &s.viewpoints.overlap);
      Read(vp, vpp, "min_z_m", 0.0, 100.0, &s.viewpoints.min_z_m);
      Read(vp, vpp, "ceiling_margin_m", 0.0, 100.0, &s.viewpoints.ceiling_margin_m);
      Read(vp, vpp, "margin_m", 0.0, 5.0, &s.viewpoints.margin_m);
      const Json& cl = Section(a, p, "clusters");
      Read(cl, p + ".clusters", "tau_initial", 1, 1000, &s.clusters.tau_initial);
      Read(cl, p + ".clusters", "tau_max", 1, 1000, &s.clusters.tau_max);
      Read(a, p, "fill_gaps", 0, 1, &s.fill_gaps);
      Read(a, p, "gap_min_gain_m2", 0.0, 1e3, &s.gap_min_gain_m2);
      Read(a, p, "prune_redundant", 0, 1, &s.prune_redundant);
      Read(a, p, "prune_max_unique_m2", 0.0, 1e3, &s.prune_max_unique_m2);
      Read(a, p, "yaw_weight_m_per_rad", 0.0, 1e3, &s.yaw_weight_m_per_rad);
      Read(a, p, "tsp_iterations", -1, 1e12, &s.tsp_iterations);
      Read(a, p, "seed", 0, 1e15, &s.seed);
    }
    return o;
  } catch (const JsonPathError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
}

GlobalPlanOptions LoadPlanOptions(const std::string& path) {
  if (path.empty()) return {};
  return PlanOptionsFromJson(ParseJson(ReadFileText(path), path), path);
}

}  // namespace asip
