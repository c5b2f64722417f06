// What a planner produces and what a flight leaves behind, as values (file formats
// asip-plan/1 and asip-run/1 in SPEC section 3; reading and writing them lives in io/).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/types.h"

namespace asip {

struct Viewpoint {
  int id = 0;
  int segment = -1;       ///< source segment, -1 when unknown
  int cluster = -1;       ///< cluster in visiting order, -1 when unknown
  Vec3 p = Vec3::Zero();  ///< m
  double yaw = 0.0;       ///< rad
  double pitch = 0.0;     ///< rad, 0 = level
};

struct SegmentInfo {
  int id = 0;
  Vec2 normal = Vec2::Zero();
  double length_m = 0.0;
};

struct ClusterInfo {
  int id = 0;
  int segment = -1;
  std::vector<int> viewpoints;  ///< viewpoint ids in visiting order
};

/// One flight of a plan split to fit a battery: from a take-off or landing point through some
/// viewpoints and down at a landing point (global/sorties.h).
struct Sortie {
  int id = 0;                   ///< rank in flying order, from 0
  Vec3 home = Vec3::Zero();     ///< take-off position [m]
  Vec3 land = Vec3::Zero();     ///< landing position, the next sortie's take-off [m]
  std::vector<int> viewpoints;  ///< viewpoint ids in flying order
  std::vector<Vec3> path;       ///< home, the viewpoints and the legs between them, land [m]
  double flight_time_s = 0.0;   ///< the stop-mode flight-time estimate of path [s]
};

/// A global plan: viewpoints in visiting order and the polyline flown through them.
struct Plan {
  std::string method = "unknown";
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();  ///< camera included
  std::vector<SegmentInfo> segments;
  std::vector<ClusterInfo> clusters;
  std::vector<Viewpoint> viewpoints;
  std::vector<Vec3> path;       ///< empty: the viewpoints in order
  std::vector<Sortie> sorties;  ///< empty: one flight along path
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
};

struct TrajectorySample {
  double t = 0.0;  ///< s
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  double yaw = 0.0;
};

/// One visit of a planned viewpoint during a run.
struct Visit {
  int viewpoint = 0;  ///< plan viewpoint id
  double t = 0.0;     ///< s
  double yaw = 0.0;   ///< rad actually held
};

/// An executed (or logged) flight.
struct Run {
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  std::optional<Plan> plan;
  std::vector<TrajectorySample> trajectory;
  std::vector<Visit> visits;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
};

/// Sets every wall-clock figure of the metrics to 0 (plan_time_s, wall_time_s, the timing_s
/// object, sim.view_decision_time_s), the plan's inside a run too, and records
/// settings.timing = "omitted": what remains depends only on the inputs, so two runs with the
/// same inputs and seed give byte-identical files.
void OmitTimings(Plan* plan);
void OmitTimings(Run* run);

/// Length of a polyline (m).
double PathLength(const std::vector<Vec3>& path);

}  // namespace asip
