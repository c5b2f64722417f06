// The SPEC section 4 metrics of a simulated run: the evaluator's figures (coverage, length,
// yaw change, occluded regions) merged with what only the simulator counted (every step).
#pragma once

#include "eval/evaluate.h"
#include "sim/mission.h"

namespace asip {

/// Evaluates result.run in `truth` with the options its settings record and writes every
/// metric of asip-run/1 into result->run.metrics. Collisions and min clearance are the worse
/// of the simulator's per-step figures and the evaluator's per-sample ones. Returns the
/// evaluator's metrics with those two (and unreachable, wall time) replaced.
RunMetrics FillRunMetrics(const Scene& truth, SimResult* result);

}  // namespace asip
