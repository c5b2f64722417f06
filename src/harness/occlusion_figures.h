// The figures of `asip bench occlusion --figure`: one scenario flown with the nominal and with
// the adaptive view angle, each drawn as a top view (SVG and PNG) with its flown trajectory.
#pragma once

#include <string>
#include <vector>

#include "harness/bench_occlusion.h"

namespace asip {

/// Flies `scenario` (drawn by RunOcclusionBench with the same `options`) once holding the
/// nominal view angle and once adapting the yaw, whatever the options' adaptation, and writes
/// DIR/occlusion_nominal.{svg,png} and DIR/occlusion_adaptive.{svg,png}, each captioned with
/// the share of the occluded region seen. Makes `dir` if it is missing.
/// @returns the paths written, in that order.
/// @throws what RunMission and WriteFigure throw (InputError for a path it cannot write).
std::vector<std::string> WriteOcclusionFigures(const OcclusionBenchOptions& options,
                                               const OcclusionScenario& scenario,
                                               const std::string& dir);

}  // namespace asip
