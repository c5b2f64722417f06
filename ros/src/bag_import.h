// A recorded flight (a rosbag of the topics docs/spec.md section 17 lists) read back as an
// asip-run/1, so `asip evaluate` and the figures score a real flight like a simulated one.
#pragma once

#include <string>

#include "world/plan.h"

namespace asip::ros1 {

struct BagImportOptions {
  std::string odom_topic = "/odom";           ///< nav_msgs/Odometry, in the scene's frame
  std::string status_topic = "/asip/status";  ///< std_msgs/String, asip-status/1 JSON
  std::string plan_topic = "/asip/plan";      ///< std_msgs/String, asip-plan/1 JSON (latched)
};

/// Reads the flight in the bag at `path`. The trajectory is the odometry from the mission's
/// start (the first status whose state is no longer "idle") to its end (the first "done" or
/// "aborted" after it), or all of it when the bag holds no status, with t measured from the
/// first sample. Visits come from the statuses' `visited` lists (time of the first status that
/// lists a viewpoint, yaw of the odometry then), skipped viewpoints from the last status, the
/// plan (and its settings, camera included) from the plan topic when recorded. Velocities come
/// from the odometry's twist, or from central differences of the positions when every twist
/// is zero (FAST-LIO2 leaves it unset). Throws InputError "PATH: what is wrong" for a file that
/// is not a bag, a topic of another type, no odometry, or a status or plan that does not parse.
Run ImportBag(const std::string& path, const BagImportOptions& options = {});

}  // namespace asip::ros1
