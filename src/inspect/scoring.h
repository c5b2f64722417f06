// Scoring the inspection product against the scene's true cracks. A detection matches a true
// crack when at least min_overlap of its length lies within match_distance_m of it; precision
// is the share of detections that match some true crack, recall the share of true cracks that
// some detection matches. Each true crack also records how finely it was seen: the smallest
// ground sampling distance of a frame that saw at least half of it.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imaging/pinhole.h"
#include "inspect/defect_fusion.h"
#include "world/scene.h"

namespace asip {

struct ScoreOptions {
  double match_distance_m = 0.05;  ///< a detection's point this near a true crack is on it, m
  double min_overlap = 0.5;        ///< share of a detection's length that must be on the crack
  double sample_m = 0.01;          ///< spacing of the points compared along polylines, m
  double visible_depth_m = 0.03;   ///< a projected crack point is visible when the frame's depth
                                   ///< there is within this of its own depth, m
  double target_gsd_mm = 2.0;      ///< GSD bound of the targets' class, mm/px
};

/// How finely one true crack was seen over the frames.
struct CrackSighting {
  double best_gsd_mm = std::numeric_limits<double>::infinity();  ///< inf: never half seen
  int frames = 0;  ///< frames that saw at least half of it
};

/// Adds one frame's view of every true crack (samples: each crack's points every sample_m).
void AddSightings(const std::vector<std::vector<Vec3>>& truth_samples, const Intrinsics& k,
                  const CameraPose& pose, const std::vector<float>& depth,
                  const ScoreOptions& options, std::vector<CrackSighting>* sightings);

/// The outcome for one true crack.
struct TruthRecord {
  double width_mm = 0.0, length_m = 0.0;
  double best_gsd_mm = std::numeric_limits<double>::infinity();
  bool recalled = false;
  double localisation_m = 0.0;  ///< best match: median distance of its points to the crack
  double length_error_m = 0.0;  ///< matched detections' total length minus the crack's
  double width_error_mm = 0.0;  ///< best match's width minus the crack's
};

/// Every figure of one inspection (or of many, concatenated).
struct InspectionScore {
  std::vector<TruthRecord> truths;
  int detections = 0;
  int matched_detections = 0;
  std::vector<int> detection_truth;  ///< per detection: the true crack it overlaps most of
                                     ///< those it matches, -1 when it matches none
};

/// Scores defects against the scene's cracks with their sightings (one per crack).
InspectionScore ScoreDefects(const std::vector<Crack>& truth,
                             const std::vector<CrackSighting>& sightings,
                             const std::vector<Defect>& defects, const ScoreOptions& options);

/// Appends b's records to a.
void MergeScores(InspectionScore* a, const InspectionScore& b);

/// Precision, recall, localisation (median, 95th percentile), length and width errors overall,
/// for the target class (width >= 1 mm seen at GSD <= target_gsd_mm) and by width class x
/// GSD class.
nlohmann::ordered_json ScoreToJson(const InspectionScore& s, const ScoreOptions& options);
/// The same as a few lines of text.
std::string ScoreToText(const InspectionScore& s, const ScoreOptions& options);

}  // namespace asip
