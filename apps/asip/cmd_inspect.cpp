// asip inspect: the inspection product of a flight (frames, cracks, defects.json, score);
// asip detect: the crack detector on plain photographs.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/error.h"
#include "formats/plan_json.h"
#include "formats/scene_json.h"
#include "inspect/inspection.h"
#include "inspect/photo_detect.h"
#include "progress.h"
#include "render/viewer_inspection.h"

namespace asip::cli {
namespace {

void AddDetectorFlags(CLI::App* cmd, std::string* detector, std::string* model) {
  cmd->add_option("--detector", *detector,
                  "Crack detector: classical, learned (the ONNX model) or both (their union); "
                  "overrides the config's detector.detector")
      ->check(CLI::IsMember({"classical", "learned", "both"}));
  cmd->add_option("--model", *model,
                  "ONNX model of the learned detector (default: models/crack-seg.onnx); "
                  "overrides detector.model");
}

void ApplyDetectorFlags(const CLI::App& cmd, const std::string& detector, const std::string& model,
                        DetectorOptions* o) {
  if (cmd.count("--detector") > 0) o->detector = detector;
  if (cmd.count("--model") > 0) o->model = model;
}

}  // namespace

void AddInspect(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect", "Render the camera's frames along a run, detect cracks, fuse them into defects");
  struct Args {
    std::string scene, run, out, config, detector, model;
    int sample_every = 0;
    bool truth_masks = false, no_images = false, no_reconstruction = false, no_viewer = false,
         quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENE", a->scene, "Scene file (asip-scene/1), its defects are the truth")
      ->required();
  cmd->add_option("RUN", a->run, "Run file (asip-run/1) of a flight in that scene")->required();
  cmd->add_option("--out", a->out,
                  "Output folder: frames, frames.json, defects.json, cloud.ply, mesh.ply, "
                  "inspection.json, report.html, viewer.html")
      ->required();
  cmd->add_option("--config", a->config,
                  "JSON inspection options (sections render, detector, fusion, score, "
                  "reconstruction)");
  cmd->add_option("--sample-every", a->sample_every,
                  "Also a frame at every N-th camera sample (0: the visited viewpoints only)")
      ->check(CLI::NonNegativeNumber);
  AddDetectorFlags(cmd, &a->detector, &a->model);
  cmd->add_flag("--no-images", a->no_images, "Do not write the frames' PNGs");
  cmd->add_flag("--truth-masks", a->truth_masks,
                "Also write frame_NNNN_truth.png: the true cracks' coverage of each pixel "
                "(255 x share), the training data of a learned detector");
  cmd->add_flag("--no-reconstruction", a->no_reconstruction,
                "No LiDAR reconstruction (cloud.ply, mesh.ply) and no score of it");
  cmd->add_flag("--no-viewer", a->no_viewer,
                "No viewer.html (the 3D viewer with the reconstruction and the defects)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, cmd] {
    const Scene scene = LoadScene(a->scene);
    const PlanOrRun input = LoadPlanOrRun(a->run);
    if (!std::holds_alternative<Run>(input)) {
      throw InputError(fmt::format("{}: a plan, not a run (asip-run/1)", a->run));
    }
    const Run& run = std::get<Run>(input);
    CheckRunInScene(scene, run, a->run, a->scene);
    InspectOptions o = LoadInspectOptions(a->config);
    if (cmd->count("--sample-every") > 0) o.sample_every = a->sample_every;
    if (a->no_images) o.write_images = false;
    if (a->truth_masks) o.truth_masks = true;
    ApplyDetectorFlags(*cmd, a->detector, a->model, &o.detector);
    if (a->no_reconstruction) o.reconstruction.enabled = false;
    std::unique_ptr<ProgressBar> bar;
    const InspectionResult r = RunInspection(
        scene, run, o, a->out,
        [&](int done, int total) {
          if (!bar) bar = std::make_unique<ProgressBar>("inspect", total, a->quiet);
          bar->Update(done);
        },
        a->scene, a->run);
    bar.reset();
    std::cout << fmt::format(
        "wrote {}: {} frames (render {:.1f} ms, detection {:.1f} ms per frame, median), {} "
        "defects\n",
        a->out, r.captures.size(), MedianOf(r.render_ms), MedianOf(r.detect_ms), r.defects.size());
    if (!scene.defects.empty()) std::cout << ScoreToText(r.score, o.score);
    std::cout << ReconstructionScoreToText(r.reconstruction_score);
    if (!a->no_viewer) {
      const std::string page = WriteInspectionViewer(scene, run, r, a->out);
      if (!page.empty()) std::cout << "wrote " << page << "\n";
    }
  });
}

void AddDetect(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "detect", "Detect cracks in photographs: a mask PNG and the polylines (JSON) per image");
  struct Args {
    std::vector<std::string> images;
    std::string out, config, detector, model;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("IMAGE", a->images, "Images (PNG, JPEG, ...)")->required();
  cmd->add_option("--out", a->out, "Output folder")->required();
  cmd->add_option("--config", a->config, "JSON inspection options (its detector section is used)");
  AddDetectorFlags(cmd, &a->detector, &a->model);
  cmd->callback([a, cmd] {
    InspectOptions o = LoadInspectOptions(a->config);
    ApplyDetectorFlags(*cmd, a->detector, a->model, &o.detector);
    const std::vector<int> found = DetectPhotos(a->images, a->out, o.detector);
    for (size_t i = 0; i < found.size(); ++i) {
      std::cout << fmt::format("{}: {} cracks -> {}/{}\n", a->images[i], found[i], a->out,
                               MaskNameOf(a->images[i]));
    }
  });
}

}  // namespace asip::cli
