// Figures of the occlusion benchmark (see occlusion_figures.h).
#include "harness/occlusion_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "eval/evaluate.h"
#include "eval/run_metrics.h"
#include "render/figure.h"

namespace asip {

std::vector<std::string> WriteOcclusionFigures(const OcclusionBenchOptions& o,
                                               const OcclusionScenario& s, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const OcclusionSetup setup = BuildOcclusionSetup(o, s);
  std::vector<std::string> written;
  for (ViewAdaptation mode : {ViewAdaptation::kNominal, ViewAdaptation::kYaw}) {
    SimResult r = RunMission(setup.truth, setup.window, OcclusionSimOptions(o.sim, mode));
    const RunMetrics m = FillRunMetrics(setup.truth, &r);
    const PlanOrRun input{r.run};
    const std::string name = mode == ViewAdaptation::kNominal ? "nominal" : "adaptive";
    const std::string title =
        fmt::format("occlusion scenario {}: {} view angle, occluded region {:.0f} % seen", s.index,
                    name, 100 * std::max(0.0, m.occluded_region_coverage));
    for (const char* ext : {".svg", ".png"}) {
      written.push_back(dir + "/occlusion_" + name + ext);
      WriteFigure(written.back(), setup.truth, &input, EvalOptionsFromSettings(r.run.settings),
                  title);
    }
  }
  return written;
}

}  // namespace asip
