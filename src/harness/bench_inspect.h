// The harness behind `asip bench inspect`: generated scenes with cracks, each planned, flown
// closed-loop with LiDAR noise and inspected (frames, detection, fusion); the scores of all
// scenes aggregated (precision, recall, localisation and length errors by width class and
// ground sampling distance; reconstruction accuracy and completeness) with the time per frame.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "global/planner.h"
#include "inspect/inspection.h"
#include "sim/mission.h"

namespace asip {

struct InspectBenchOptions {
  int scenes = 10;                     ///< generated scenes (seeds seed .. seed + scenes - 1)
  int defects = 10;                    ///< cracks per scene
  int config = 1;                      ///< scene configuration (SPEC section 5)
  double scale = 1.0;                  ///< scene scale (boundary area and component count)
  int obstacles = 0;                   ///< hidden boxes per scene
  uint64_t seed = 1;                   ///< first scene seed
  double noise_std_m = 0.02;           ///< LiDAR range noise of the flights, m
  GlobalPlanOptions plan;              ///< the global planner's settings (method asip)
  SimOptions sim;                      ///< the simulator's settings
  InspectOptions inspect;              ///< frames, detector, fusion and scoring
  std::vector<std::string> detectors;  ///< detectors compared on the same flights and frames
                                       ///< (classical, learned, both); empty: inspect's own
};

/// One scene's figures.
struct InspectBenchSample {
  uint64_t seed = 0;
  int frames = 0, defects = 0, true_cracks = 0;
  double render_ms_median = 0.0, detect_ms_median = 0.0;
  InspectionScore score;
  nlohmann::ordered_json reconstruction;  ///< ReconstructionScoreToJson of the scene
  double reconstruction_ms = 0.0;
};

/// One detector's figures over every scene. A detection's width class is that of the true
/// crack it matches, else that of its own estimated width.
struct DetectorBenchFigures {
  std::string detector;
  InspectionScore total;                   ///< every scene's records together
  std::vector<double> detection_width_mm;  ///< per detection, the width that classes it
  std::vector<double> detect_ms;           ///< per frame: regions, detector, lifting, ms
  std::vector<double> model_ms;            ///< per frame: the learned model's inference, ms
};

/// Per width class (all, <0.6, 0.6-1, 1-2, >=2 mm, and 0.3-1 / >= 1 mm together): true cracks,
/// found, recall, detections, matched, precision, F1, median localisation.
nlohmann::ordered_json DetectorClassesToJson(const DetectorBenchFigures& f);

struct InspectBenchReport {
  std::vector<DetectorBenchFigures> detectors;  ///< one per InspectBenchOptions::detectors
  std::vector<InspectBenchSample> samples;
  InspectionScore total;               ///< every scene's records together (first detector)
  ReconstructionScore reconstruction;  ///< every scene's points and areas together
  std::vector<double> render_ms;       ///< every frame's render time, ms
  std::vector<double> detect_ms;  ///< every frame's detection time (regions, detector, lift), ms
};

/// Called after each scene with (done, total).
using InspectBenchProgress = std::function<void(int, int)>;

/// Flies and inspects every scene in turn, each flight once per detector (the reconstruction
/// with the first alone). Throws std::invalid_argument for bad counts.
InspectBenchReport RunInspectBench(const InspectBenchOptions& options,
                                   const InspectBenchProgress& progress = {});

/// The report as JSON: the options, per scene figures, the aggregated score, timings.
nlohmann::ordered_json InspectBenchToJson(const InspectBenchReport& r,
                                          const InspectBenchOptions& o);
/// The aggregated score and timings as text.
std::string InspectBenchToText(const InspectBenchReport& r, const InspectBenchOptions& o);

}  // namespace asip
