// Resuming an interrupted run (`asip simulate --resume RUN`): the plan's viewpoints that the run
// neither visited nor skipped for a reason of their own are flown from where it stopped, on its
// clock, and the two flights become one run. The trajectory, the visits, the skips and the
// replacements go on from the interrupted run's, so the coverage so far carries over; the live
// maps start afresh (the run file does not hold them), as after a restart of the vehicle.
#pragma once

#include <string>
#include <vector>

#include "sim/mission.h"
#include "sim/sim_options.h"
#include "world/plan.h"
#include "world/scene.h"

namespace asip {

/// Where an interrupted run stopped and what of its plan is done.
struct ResumePoint {
  SimStart start;         ///< the last trajectory sample (its time, position and yaw), at rest
  std::vector<int> done;  ///< plan viewpoint ids visited, or skipped for a reason of their own
  int left = 0;           ///< plan viewpoints still to fly
};

/// Whether a skip's reason is the mission's end rather than the viewpoint's own: the run's
/// `stop_reason`, or a time limit when the run timed out.
bool EndedWithMission(const Run& run, const std::string& reason);

/// What is left of `run` (`run_file` names it in errors). Throws InputError "RUN: no plan
/// inside: ...", "RUN: trajectory: empty, nothing to resume from" and "RUN: every viewpoint of
/// its plan was visited or skipped: nothing to resume".
ResumePoint ResumePointOf(const Run& run, const std::string& run_file);

/// `plan` without the viewpoints `done`; its sorties keep the others in order, and a sortie
/// left with none is dropped (ids renumbered in flying order).
Plan RemainingPlan(const Plan& plan, const std::vector<int>& done);

/// Flies what is left of `interrupted` (file `run_file`) in `truth` with `options` (its start is
/// set here; its abort_at_s applies to the resumed flight) and returns the whole mission: the
/// interrupted run's trajectory, visits, skips (those of its own), replacements, counters and
/// sorties followed by the resumed flight's, the full plan, and metrics.resumes listing where
/// each resumption took off. Throws InputError as ResumePointOf, and "RUN: its last position
/// (X, Y, Z) is not in the free space of the scene: the run is not of this scene".
SimResult ResumeMission(const Scene& truth, const Run& interrupted, const std::string& run_file,
                        const SimOptions& options);

}  // namespace asip
