// The inspection product of one flight (`asip inspect`): the camera's frames rendered at the
// run's capture points, cracks detected in each, lifted onto the wall faces and fused into
// defects, and everything scored against the scene's true cracks.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "imaging/frame_render.h"
#include "inspect/recon_scoring.h"
#include "inspect/reconstruction.h"
#include "inspect/scoring.h"
#include "world/plan.h"

namespace asip {

/// Every setting of an inspection; recorded in frames.json and inspection.json.
struct InspectOptions {
  bool visits = true;        ///< a frame at each visited viewpoint (its time, position and yaw)
  int sample_every = 0;      ///< also every N-th camera sample of the trajectory (0: none)
  bool write_images = true;  ///< write each frame's PNGs (colour, depth, surface id)
  bool truth_masks = false;  ///< also write each frame's true crack coverage (TruthMaskOf)
  FrameRenderOptions render;
  DetectorOptions detector;
  FusionOptions fusion;
  ScoreOptions score;
  ReconstructionOptions reconstruction;
};

nlohmann::ordered_json InspectOptionsToJson(const InspectOptions& o);
/// Reads the keys present (sections render, detector, fusion, score, reconstruction); throws
/// std::runtime_error "section.key: what is wrong", also for an unknown key.
InspectOptions InspectOptionsFromJson(const nlohmann::json& j, const InspectOptions& base = {});

/// Options from a JSON file (empty path: the defaults); throws InputError "FILE: key: what is
/// wrong".
InspectOptions LoadInspectOptions(const std::string& path);

/// A capture point: when and from where a frame is taken.
struct Capture {
  double t = 0.0;      ///< s
  int viewpoint = -1;  ///< the visited viewpoint, -1 for a camera sample
  CameraPose pose;
};

/// The capture points of a run: its visits (position interpolated at the visit's time, the
/// yaw it held, the viewpoint's pitch when the run holds its plan), then every sample_every-th
/// pose sampled at camera_rate_hz; in time order.
std::vector<Capture> CapturePoints(const Run& run, double camera_rate_hz, const InspectOptions& o);

/// Throws InputError "RUN: ..." when the run cannot be of the scene: no trajectory, or a
/// sample outside the boundary, inside a wall or outside [0, wall_height].
void CheckRunInScene(const Scene& scene, const Run& run, const std::string& run_file,
                     const std::string& scene_file);

struct InspectionResult {
  std::vector<Capture> captures;
  std::vector<Defect> defects;
  InspectionScore score;
  std::vector<double> render_ms, detect_ms;  ///< per frame, wall clock
  std::vector<double> model_ms;   ///< per frame, the learned model's share of detect_ms (0: none)
  Reconstruction reconstruction;  ///< empty when options.reconstruction.enabled is off
  ReconstructionScore reconstruction_score;
  double reconstruction_ms = 0.0;  ///< LiDAR, cleaning, meshing, colouring, wall clock
};

/// Called after each frame with (done, total).
using InspectProgress = std::function<void(int, int)>;

/// Runs the whole product. With a non-empty out_dir, writes there (atomically, each file):
/// the frames' PNGs (write_images), frames.json, defects.json, cloud.ply and mesh.ply (the
/// reconstruction, unless it is off), inspection.json (settings, score, timings) and
/// report.html (report_html.h; its heading names scene_name and run_name). The camera and
/// camera_rate_hz come from the run's settings.
InspectionResult RunInspection(const Scene& scene, const Run& run, const InspectOptions& options,
                               const std::string& out_dir, const InspectProgress& progress = {},
                               const std::string& scene_name = "",
                               const std::string& run_name = "");

/// inspection.json: settings, frame and defect counts, the score, median timings per frame.
nlohmann::ordered_json InspectionToJson(const InspectionResult& r, const InspectOptions& o);
/// Median of the values (0 for none).
double MedianOf(std::vector<double> v);

/// File name of frame i's truth mask: frame_NNNN_truth.png.
std::string FrameTruthName(int index);
/// The true cracks' coverage of each pixel of a frame as 8-bit grey: round(255 x coverage).
std::vector<uint8_t> TruthMaskOf(const Frame& frame);

/// Grey levels of an RGB image (ITU-R BT.601 weights).
std::vector<uint8_t> GreyOf(const std::vector<uint8_t>& rgb);

}  // namespace asip
