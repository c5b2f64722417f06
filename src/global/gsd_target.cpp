// Planning to a ground sampling distance (see gsd_target.h).
#include "global/gsd_target.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace asip {
namespace {

// Step of the search for room in front of a face, m.
constexpr double kRoomStep_m = 0.05;

// Tangents of the camera's half fields of view.
double TanHalf(double fov_deg) { return std::tan(DegToRad(0.5 * fov_deg)); }

// The pitch aiming a camera at height z, standoff d, at the centre of the band of cells from
// `near` to `far` (beyond the level rows of the flight height z), rad.
double EdgePitch(double z, double near, double far, double d) {
  return std::atan2(0.5 * (near + far) - z, d);
}

}  // namespace

GsdGeometry GsdGeometryOf(const CameraModel& camera, const GsdTarget& target) {
  GsdGeometry g;
  g.gsd_mm = target.gsd_mm;
  g.overlap = target.overlap;
  const double th = TanHalf(camera.hfov_deg), tv = TanHalf(camera.vfov_deg);
  const double k_mm = 1000.0 * 2.0 * th / static_cast<double>(camera.image_width_px);
  g.reach_m = target.gsd_mm / k_mm;
  // The whole level image at the target (its corners exactly), within the useful depth.
  g.standoff_m = std::min(g.reach_m / (1.0 + th * th + tv * tv), camera.range_max_m);
  if (g.standoff_m < camera.range_min_m) {
    throw std::invalid_argument(
        fmt::format("{:g} mm/px needs a standoff of {:.3f} m, nearer than the camera's "
                    "range_min_m = {:g} m",
                    target.gsd_mm, g.standoff_m, camera.range_min_m));
  }
  g.footprint_w_m = 2.0 * g.standoff_m * th;
  g.footprint_h_m = 2.0 * g.standoff_m * tv;
  g.spacing_m = g.footprint_w_m * (1.0 - target.overlap);
  g.row_spacing_m = g.footprint_h_m * (1.0 - target.overlap);
  return g;
}

double GsdHalfWidth(const GsdGeometry& g, double s, double w) {
  const double u2 = s * (g.reach_m - s) - w * w;
  return u2 > 0 ? std::sqrt(u2) : 0.0;
}

GlobalPlanOptions GsdPlanning(const GlobalPlanOptions& options, double wall_height) {
  if (options.common.gsd.gsd_mm <= 0) return options;
  const GsdGeometry g = GsdGeometryOf(options.common.camera, options.common.gsd);
  GlobalPlanOptions o = options;
  ViewpointOptions& v = o.asip.viewpoints;
  v.standoff_m = g.standoff_m;
  v.min_standoff_m = std::min(v.min_standoff_m, g.standoff_m);
  v.overlap = g.overlap;
  v.vertical_overlap = g.overlap;
  v.gsd_reach_m = g.reach_m;
  // The pattern's area thresholds (redundancy pruning, gap filling) are sized for its footprint
  // at the nominal standoff; at s_G the footprint's area is (s_G / s)^2 of that, and so are
  // they: else a viewpoint that alone sees a tenth of its small footprint is pruned.
  const double area_scale =
      std::min(1.0, std::pow(g.standoff_m / options.asip.viewpoints.standoff_m, 2));
  o.asip.prune_max_unique_m2 *= area_scale;
  o.asip.gap_min_gain_m2 *= area_scale;
  // The baselines: candidates at the standoff and at half the reach (where the disc of cells
  // at the target is widest), at the level rows' heights, spaced as the pattern's columns; the
  // edge heights also pitched toward the bands beyond the level rows.
  const double tv = TanHalf(o.common.camera.vfov_deg);
  const FlightHeights h = FlightHeightsOf(wall_height, v);
  const double keep = (1.0 - g.overlap) * g.standoff_m * tv;
  const double c_lo = v.cell_margin_m, c_hi = wall_height - v.cell_margin_m;
  for (SurfaceCandidateOptions* c : {&o.fc.candidates, &o.hcpp.candidates}) {
    c->distances_m = {g.standoff_m};
    const double half = std::min(0.5 * g.reach_m, o.common.camera.range_max_m);
    if (std::abs(half - g.standoff_m) > 0.05) c->distances_m.push_back(half);
    std::vector<double> zs = GsdLevelRows(g.standoff_m, wall_height, tv, v);
    zs.erase(std::unique(zs.begin(), zs.end()), zs.end());
    c->heights_m = zs;
    c->sample_step_m = std::max(0.05, g.spacing_m);
    c->gsd_pitch_up_rad =
        c_hi > h.z_hi + keep ? EdgePitch(h.z_hi, h.z_hi + keep, c_hi, g.standoff_m) : 0.0;
    c->gsd_pitch_down_rad =
        c_lo < h.z_lo - keep ? EdgePitch(h.z_lo, h.z_lo - keep, c_lo, g.standoff_m) : 0.0;
  }
  return o;
}

namespace {

// Why a cell is not seen at the target: the kinds of GsdReport.
enum class Shortfall { kTooHigh, kTooLow, kNoRoom, kMissed };

const char* KindName(Shortfall k) {
  switch (k) {
    case Shortfall::kTooHigh:
      return "too_high";
    case Shortfall::kTooLow:
      return "too_low";
    case Shortfall::kNoRoom:
      return "no_room";
    case Shortfall::kMissed:
      return "missed";
  }
  return "";
}

// Whether some hover position keeps the clearance within the reach of column c: at angle phi
// from the face normal (0, +-30, +-50 degrees) and distance t up to L cos(phi) (beyond, the
// view is coarser than the target even at the column), every kRoomStep_m from the camera's
// range_min_m.
bool RoomInFront(const PlanningContext& ctx, const CellColumn& col, const Vec2& n, double reach,
                 double clearance) {
  const double lo = std::max(kRoomStep_m, ctx.options().camera.range_min_m);
  for (double phi_deg : {0.0, 30.0, -30.0, 50.0, -50.0}) {
    const double phi = DegToRad(phi_deg);
    const Vec2 dir(std::cos(phi) * n.x() - std::sin(phi) * n.y(),
                   std::sin(phi) * n.x() + std::cos(phi) * n.y());
    const double hi = std::min(reach * std::cos(phi), ctx.options().camera.range_max_m);
    for (double t = lo; t <= hi + 1e-9; t += kRoomStep_m) {
      if (ctx.Usable(col.xy + t * dir, clearance)) return true;
    }
  }
  return false;
}

std::string ReasonText(Shortfall k, const GsdGeometry& g, const FlightHeights& h,
                       double clearance) {
  switch (k) {
    case Shortfall::kTooHigh:
      return fmt::format(
          "cells above z = {:.2f} m: more than L / 2 = {:.2f} m above the highest flight height "
          "{:.2f} m (wall height - ceiling_margin_m), coarser than {:g} mm/px from any standoff",
          h.z_hi + 0.5 * g.reach_m, 0.5 * g.reach_m, h.z_hi, g.gsd_mm);
    case Shortfall::kTooLow:
      return fmt::format(
          "cells below z = {:.2f} m: more than L / 2 = {:.2f} m below the lowest flight height "
          "{:.2f} m (min_z_m), coarser than {:g} mm/px from any standoff",
          h.z_lo - 0.5 * g.reach_m, 0.5 * g.reach_m, h.z_lo, g.gsd_mm);
    case Shortfall::kNoRoom:
      return fmt::format(
          "no room for the UAV within L cos(angle) of the face (L = {:.2f} m, the distance at "
          "which one pixel spans {:g} mm head-on): it needs {:.2f} m of clearance",
          g.reach_m, g.gsd_mm, clearance);
    case Shortfall::kMissed:
      return fmt::format(
          "within reach, but not seen at {:g} mm/px by the plan (occluded, at grazing "
          "incidence, or between viewpoints)",
          g.gsd_mm);
  }
  return "";
}

}  // namespace

nlohmann::ordered_json GsdReport(const PlanningContext& ctx, const GlobalPlanOptions& options,
                                 const GsdGeometry& g, const Plan& plan) {
  const TargetSurface& ts = ctx.surface();
  std::vector<uint8_t> seen(ts.cell_count(), 0);
  for (const Viewpoint& v : plan.viewpoints)
    ctx.visibility().MarkSeen({v.p, v.yaw, v.pitch}, &seen);
  const FlightHeights h = FlightHeightsOf(ts.wall_height, options.asip.viewpoints);
  const double clearance = options.common.uav.radius_m + options.asip.viewpoints.margin_m;
  const int rows = ts.rows();
  // Per face and kind: the area left unseen at the target.
  std::map<std::pair<int, int>, double> area;
  std::map<Shortfall, double> total;
  for (size_t c = 0; c < ts.columns.size(); ++c) {
    const CellColumn& col = ts.columns[c];
    const Vec2& n = ts.faces[col.face].normal;
    int room = -1;  // unknown until a cell of the column needs it
    for (int r = 0; r < rows; ++r) {
      const size_t cell = c * rows + r;
      if (seen[cell]) continue;
      const double z = ts.row_z[r];
      Shortfall k = Shortfall::kMissed;
      if (z > h.z_hi + 0.5 * g.reach_m) {
        k = Shortfall::kTooHigh;
      } else if (z < h.z_lo - 0.5 * g.reach_m) {
        k = Shortfall::kTooLow;
      } else {
        if (room < 0) room = RoomInFront(ctx, col, n, g.reach_m, clearance) ? 1 : 0;
        if (room == 0) k = Shortfall::kNoRoom;
      }
      area[{col.face, static_cast<int>(k)}] += ts.CellArea(cell);
      total[k] += ts.CellArea(cell);
    }
  }
  nlohmann::ordered_json faces = nlohmann::ordered_json::array();
  for (const auto& [key, a] : area) {
    const Face& f = ts.faces[key.first];
    const Shortfall k = static_cast<Shortfall>(key.second);
    faces.push_back({{"face", key.first},
                     {"a", {f.a.x(), f.a.y()}},
                     {"b", {f.b.x(), f.b.y()}},
                     {"kind", KindName(k)},
                     {"area_m2", a},
                     {"reason", ReasonText(k, g, h, clearance)}});
  }
  const double target_area = ts.TotalArea();
  nlohmann::ordered_json shares = nlohmann::ordered_json::object();
  for (Shortfall k :
       {Shortfall::kTooHigh, Shortfall::kTooLow, Shortfall::kNoRoom, Shortfall::kMissed}) {
    shares[KindName(k)] = target_area > 0 ? total[k] / target_area : 0.0;
  }
  return {{"target_mm", g.gsd_mm},
          {"overlap", g.overlap},
          {"reach_m", g.reach_m},
          {"standoff_m", g.standoff_m},
          {"footprint_w_m", g.footprint_w_m},
          {"footprint_h_m", g.footprint_h_m},
          {"spacing_m", g.spacing_m},
          {"row_spacing_m", g.row_spacing_m},
          {"coverage", target_area > 0 ? ts.FlaggedArea(seen) / target_area : 0.0},
          {"unseen_share", shares},
          {"faces", faces}};
}

std::string FormatGsdRecord(const nlohmann::ordered_json& r) {
  const auto num = [&](const char* key) { return r.at(key).get<double>(); };
  const auto& u = r.at("unseen_share");
  return fmt::format(
      "at {:g} mm/px, overlap {:g} %: standoff {:.3f} m, spacing {:.3f} m, rows {:.3f} m apart; "
      "coverage at the target {:.2f} %; unseen at it: too high {:.2f} %, too low {:.2f} %, "
      "no room {:.2f} %, missed {:.2f} % ({} faces in metrics.gsd.faces)\n",
      num("target_mm"), 100 * num("overlap"), num("standoff_m"), num("spacing_m"),
      num("row_spacing_m"), 100 * num("coverage"), 100 * u.at("too_high").get<double>(),
      100 * u.at("too_low").get<double>(), 100 * u.at("no_room").get<double>(),
      100 * u.at("missed").get<double>(), r.at("faces").size());
}

}  // namespace asip
