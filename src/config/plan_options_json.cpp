// Planning options from JSON (see plan_options_json.h).
#include "config/plan_options_json.h"

#include <fmt/format.h>

#include "config/options_json_internal.h"
#include "formats/json_util.h"
#include "global/asip_planner.h"
#include "global/fc_style.h"
#include "global/hcpp_style.h"
#include "global/planner.h"
#include "global/planning_context.h"

namespace asip {
namespace {

using Json = nlohmann::ordered_json;

using io_internal::Read;
using io_internal::ReadList;
using io_internal::Section;

// The options the two baselines share, from their config section (path p).
template <typename Options>
void ReadBaseline(const Json& a, const std::string& p, Options* s) {
  const Json& sub = Section(a, p, "subspaces");
  Read(sub, p + ".subspaces", "tile_m", 0.5, 1e3, &s->subspaces.tile_m);
  Read(sub, p + ".subspaces", "min_area_m2", 0.0, 1e6, &s->subspaces.min_area_m2);
  const Json& cand = Section(a, p, "candidates");
  const std::string cp = p + ".candidates";
  Read(cand, cp, "sample_step_m", 0.05, 100.0, &s->candidates.sample_step_m);
  ReadList(cand, cp, "distances_m", 0.1, 100.0, &s->candidates.distances_m);
  ReadList(cand, cp, "heights_m", 0.0, 100.0, &s->candidates.heights_m);
  Read(cand, cp, "margin_m", 0.0, 5.0, &s->candidates.margin_m);
  ReadList(cand, cp, "yaw_offsets_deg", -180.0, 180.0, &s->candidates.yaw_offsets_deg);
  Read(cand, cp, "mean_direction_yaw", 0, 1, &s->candidates.mean_direction_yaw);
  const Json& cover = Section(a, p, "cover");
  Read(cover, p + ".cover", "min_gain_m2", 0.0, 1e3, &s->cover.min_gain_m2);
  Read(cover, p + ".cover", "max_picks", -1, 1e9, &s->cover.max_picks);
  Read(a, p, "prune_redundant", 0, 1, &s->prune_redundant);
  Read(a, p, "prune_max_unique_m2", 0.0, 1e3, &s->prune_max_unique_m2);
  const Json& tour = Section(a, p, "tour");
  const std::string tp = p + ".tour";
  Read(tour, tp, "global_iterations", 0, 1e12, &s->tour.global_iterations);
  Read(tour, tp, "local_iterations_per_node", 0, 1e9, &s->tour.local_iterations_per_node);
  Read(tour, tp, "local_min_iterations", 0, 1e12, &s->tour.local_min_iterations);
  Read(tour, tp, "exit_toward_next", 0, 1, &s->tour.exit_toward_next);
  Read(tour, tp, "seed", 0, 1e15, &s->tour.seed);
}

}  // namespace

Json PlanOptionsToJson(const GlobalPlanOptions& o) {
  Json k = CommonOptionsToJson(o.common);
  k["asip"] = AsipOptionsToJson(o.asip);
  k["asip-paper"] = AsipOptionsToJson(PaperAlgorithmOne(o.asip));
  k["flat"] = AsipOptionsToJson(o.asip);
  k["fc-style"] = FcStyleOptionsToJson(o.fc, o.common.uav);
  k["hcpp-style"] = HcppStyleOptionsToJson(o.hcpp);
  return k;
}

GlobalPlanOptions PlanOptionsFromJson(const Json& j, const std::string& file, GlobalPlanOptions o) {
  try {
    RequireObject(j, "(top level)");
    // Every key a plan records, for any method (`clustering` is recorded but set by the method),
    // and the `timing` record of a plan written without timings, which plans nothing.
    static const Json kKnown = [] {
      Json k = PlanOptionsToJson(GlobalPlanOptions{});
      k["timing"] = "omitted";
      k["camera"]["intrinsics"] = {{"fx", 0}, {"fy", 0}, {"cx", 0}, {"cy", 0}};
      k["gsd"] = {{"target_mm", 0}, {"overlap", 0}};
      k["sorties"] = SortieOptionsToJson(SortieOptions{});
      return k;
    }();
    io_internal::RejectUnknownKeys(j, "", kKnown);
    if (j.contains("timing") && j.at("timing") != "omitted") {
      throw JsonPathError("timing",
                          "takes only \"omitted\" (the record of a plan written without timings)");
    }
    if (j.contains("camera")) {
      try {
        o.common.camera = CameraFromJson(nlohmann::json(j.at("camera")), o.common.camera);
      } catch (const std::runtime_error& e) {
        throw JsonPathError("camera", e.what());
      }
    }
    Read(j, "", "cell_size_m", 0.01, 1.0, &o.common.cell_size_m);
    const Json& gsd = Section(j, "", "gsd");
    Read(gsd, "gsd", "target_mm", 0.0, 1000.0, &o.common.gsd.gsd_mm);
    Read(gsd, "gsd", "overlap", 0.0, 0.9, &o.common.gsd.overlap);
    const Json& sorties = Section(j, "", "sorties");
    Read(sorties, "sorties", "max_flight_s", 0.0, 1e6, &o.common.sorties.max_flight_s);
    Read(sorties, "sorties", "reserve", 0.0, 0.9, &o.common.sorties.reserve);
    Read(sorties, "sorties", "max_rotations", 1, 1e6, &o.common.sorties.max_rotations);
    Read(sorties, "sorties", "reverse", 0, 1, &o.common.sorties.reverse);
    const Json& uav = Section(j, "", "uav");
    Read(uav, "uav", "radius_m", 0.01, 5.0, &o.common.uav.radius_m);
    Read(uav, "uav", "margin_m", 0.0, 5.0, &o.common.travel.margin_m);
    const Json& travel = Section(j, "", "travel");
    Read(travel, "travel", "grid_m", 0.02, 10.0, &o.common.travel.grid_m);
    Read(travel, "travel", "merge_nodes_m", 0.0, 10.0, &o.common.travel.merge_nodes_m);
    for (const char* method : {"asip", "asip-paper", "flat"}) {
      const Json& a = Section(j, "", method);
      const std::string p = method;
      // asip-paper fixes fill_gaps, prune_redundant and yaw_weight_m_per_rad (its record shows
      // the fixed values); its other keys are the asip section's.
      const bool paper = p == "asip-paper";
      AsipOptions& s = o.asip;
      const Json& seg = Section(a, p, "segmentation");
      Read(seg, p + ".segmentation", "smoothness_deg", 0.1, 180.0, &s.segmentation.smoothness_deg);
      Read(seg, p + ".segmentation", "curvature_max_per_m", 0.0, 1e6,
           &s.segmentation.curvature_max_per_m);
      Read(seg, p + ".segmentation", "neighbour_factor", 1.0, 10.0,
           &s.segmentation.neighbour_factor);
      const Json& vp = Section(a, p, "viewpoints");
      const std::string vpp = p + ".viewpoints";
      Read(vp, vpp, "standoff_m", 0.1, 100.0, &s.viewpoints.standoff_m);
      Read(vp, vpp, "min_standoff_m", 0.1, 100.0, &s.viewpoints.min_standoff_m);
      Read(vp, vpp, "overlap", 0.0, 0.9, &s.viewpoints.overlap);
      Read(vp, vpp, "vertical_overlap", 0.0, 0.9, &s.viewpoints.vertical_overlap);
      Read(vp, vpp, "min_z_m", 0.0, 100.0, &s.viewpoints.min_z_m);
      Read(vp, vpp, "ceiling_margin_m", 0.0, 100.0, &s.viewpoints.ceiling_margin_m);
      Read(vp, vpp, "margin_m", 0.0, 5.0, &s.viewpoints.margin_m);
      const Json& cl = Section(a, p, "clusters");
      Read(cl, p + ".clusters", "tau_initial", 1, 1000, &s.clusters.tau_initial);
      Read(cl, p + ".clusters", "tau_max", 1, 1000, &s.clusters.tau_max);
      if (!paper) Read(a, p, "fill_gaps", 0, 1, &s.fill_gaps);
      Read(a, p, "gap_min_gain_m2", 0.0, 1e3, &s.gap_min_gain_m2);
      if (!paper) Read(a, p, "prune_redundant", 0, 1, &s.prune_redundant);
      Read(a, p, "prune_max_unique_m2", 0.0, 1e3, &s.prune_max_unique_m2);
      if (!paper) Read(a, p, "yaw_weight_m_per_rad", 0.0, 1e3, &s.yaw_weight_m_per_rad);
      Read(a, p, "tsp_iterations", -1, 1e12, &s.tsp_iterations);
      Read(a, p, "seed", 0, 1e15, &s.seed);
    }
    const Json& fc = Section(j, "", "fc-style");
    ReadBaseline(fc, "fc-style", &o.fc);
    // The UAV's limits, recorded with the one method whose cost uses them.
    Read(fc, "fc-style", "v_max", 1e-3, 100.0, &o.common.uav.v_max_m_s);
    Read(fc, "fc-style", "yaw_rate_max", 1e-3, 100.0, &o.common.uav.yaw_rate_max_rad_s);
    ReadBaseline(Section(j, "", "hcpp-style"), "hcpp-style", &o.hcpp);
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
