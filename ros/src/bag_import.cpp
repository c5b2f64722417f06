// Reading a recorded flight from a rosbag (see bag_import.h), with Debian's rosbag library.
#include "bag_import.h"

#include <fmt/format.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "common/error.h"
#include "conversions.h"
#include "formats/plan_json.h"

namespace asip::ros1 {

namespace {

using Json = nlohmann::ordered_json;

// One status message, as far as the import needs it.
struct Status {
  double t = 0.0;  // bag stamp [s]
  std::string state;
  std::vector<int> visited;
  Json skipped = Json::array();
};

// The messages of one topic, checked to be of type T; the topic's type name otherwise.
template <typename T>
std::vector<typename T::ConstPtr> Messages(const rosbag::Bag& bag, const std::string& topic,
                                           const std::string& path) {
  std::vector<typename T::ConstPtr> out;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    typename T::ConstPtr p = m.instantiate<T>();
    if (!p) {
      throw InputError(fmt::format("{}: topic {} holds {}, not {}", path, topic, m.getDataType(),
                                   ros::message_traits::DataType<T>::value()));
    }
    out.push_back(p);
  }
  return out;
}

std::vector<Status> ReadStatuses(const rosbag::Bag& bag, const std::string& topic,
                                 const std::string& path) {
  std::vector<Status> out;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    std_msgs::String::ConstPtr p = m.instantiate<std_msgs::String>();
    if (!p) {
      throw InputError(
          fmt::format("{}: topic {} holds {}, not std_msgs/String", path, topic, m.getDataType()));
    }
    const std::string where = fmt::format("{}: {} message {}", path, topic, out.size());
    const Json j = Json::parse(p->data, nullptr, false);
    if (!j.is_object() || !j.contains("state") || !j.at("state").is_string()) {
      throw InputError(where + ": not an asip-status/1 object with a state");
    }
    Status s;
    s.t = m.getTime().toSec();
    s.state = j.at("state").get<std::string>();
    if (j.contains("visited")) {
      if (!j.at("visited").is_array()) throw InputError(where + ": visited: not an array");
      for (const Json& v : j.at("visited")) {
        if (!v.is_number_integer()) throw InputError(where + ": visited: not an integer id");
        s.visited.push_back(v.get<int>());
      }
    }
    if (j.contains("skipped")) s.skipped = j.at("skipped");
    out.push_back(std::move(s));
  }
  return out;
}

// The mission's time window [start, end] from the statuses (all of the bag without them).
std::pair<double, double> MissionWindow(const std::vector<Status>& statuses) {
  double start = -1e300, end = 1e300;
  size_t i = 0;
  while (i < statuses.size() && statuses[i].state == "idle") ++i;
  if (i < statuses.size()) start = statuses[i].t;
  for (; i < statuses.size(); ++i) {
    if (statuses[i].state == "done" || statuses[i].state == "aborted") {
      end = statuses[i].t;
      break;
    }
  }
  return {start, end};
}

std::vector<TrajectorySample> Trajectory(const std::vector<nav_msgs::Odometry::ConstPtr>& odom,
                                         std::pair<double, double> window,
                                         const std::string& path) {
  std::vector<TrajectorySample> out;
  bool any_twist = false;
  for (size_t i = 0; i < odom.size(); ++i) {
    OdomState s;
    try {
      s = FromOdometry(*odom[i]);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: odometry message {}: {}", path, i, e.what()));
    }
    if (s.t < window.first || s.t > window.second) continue;
    if (!out.empty() && s.t <= out.back().t) continue;  // repeated or out-of-order stamps
    any_twist = any_twist || s.v.squaredNorm() > 0;
    out.push_back({s.t, s.p, s.v, s.yaw});
  }
  if (out.empty()) throw InputError(fmt::format("{}: no odometry during the mission", path));
  if (!any_twist && out.size() >= 2) {
    for (size_t i = 0; i < out.size(); ++i) {
      const size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, out.size() - 1);
      out[i].v = (out[b].p - out[a].p) / (out[b].t - out[a].t);
    }
  }
  return out;
}

// Yaw of the trajectory at time t (the sample at or just before t).
double YawAt(const std::vector<TrajectorySample>& traj, double t) {
  auto it = std::upper_bound(traj.begin(), traj.end(), t,
                             [](double x, const TrajectorySample& s) { return x < s.t; });
  return it == traj.begin() ? traj.front().yaw : std::prev(it)->yaw;
}

// Visits at the bag times of the statuses (the trajectory's clock before it is shifted).
std::vector<Visit> Visits(const std::vector<Status>& statuses,
                          const std::vector<TrajectorySample>& traj) {
  std::vector<Visit> out;
  std::map<int, bool> seen;
  for (const Status& s : statuses) {
    for (int id : s.visited) {
      if (seen[id]) continue;
      seen[id] = true;
      out.push_back({id, s.t, YawAt(traj, s.t)});
    }
  }
  return out;
}

std::optional<Plan> ReadPlan(const rosbag::Bag& bag, const std::string& topic,
                             const std::string& path) {
  const auto msgs = Messages<std_msgs::String>(bag, topic, path);
  if (msgs.empty()) return std::nullopt;
  const PlanOrRun p = PlanOrRunFromJsonText(msgs.back()->data, path + ": " + topic);
  if (!std::holds_alternative<Plan>(p)) {
    throw InputError(fmt::format("{}: {}: not an asip-plan/1", path, topic));
  }
  return std::get<Plan>(p);
}

}  // namespace

Run ImportBag(const std::string& path, const BagImportOptions& options) {
  rosbag::Bag bag;
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw InputError(fmt::format("{}: not a readable ROS bag ({})", path, e.what()));
  }
  const auto odom = Messages<nav_msgs::Odometry>(bag, options.odom_topic, path);
  if (odom.empty()) {
    throw InputError(fmt::format("{}: no nav_msgs/Odometry on topic {}", path, options.odom_topic));
  }
  const std::vector<Status> statuses = ReadStatuses(bag, options.status_topic, path);
  Run run;
  run.plan = ReadPlan(bag, options.plan_topic, path);
  if (run.plan) run.settings = run.plan->settings;
  run.settings["source"] = {{"bag", path}, {"odom_topic", options.odom_topic}};
  const auto window = MissionWindow(statuses);
  run.trajectory = Trajectory(odom, window, path);
  run.visits = Visits(statuses, run.trajectory);
  const double t0 = run.trajectory.front().t;  // the run's clock starts at its first sample
  for (TrajectorySample& s : run.trajectory) s.t -= t0;
  for (Visit& v : run.visits) v.t = std::max(0.0, v.t - t0);
  run.metrics["duration_s"] = run.trajectory.back().t;
  if (!statuses.empty()) run.metrics["unreachable_viewpoints"] = statuses.back().skipped;
  return run;
}

}  // namespace asip::ros1
