// asip import-bag: a recorded flight (rosbag) as an asip-run/1, through the ROS 1 adapter.
// A build without ROS 1 keeps the command and says what it lacks.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.h"
#include "common/error.h"
#include "formats/plan_json.h"
#ifdef ASIP_WITH_ROS
#include "bag_import.h"
#endif

namespace asip::cli {

void AddImportBag(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import-bag", "Turn a recorded flight (rosbag: odometry, asip status, plan) into a run");
  struct Args {
    std::string bag, out, odom = "/odom", status = "/asip/status", plan = "/asip/plan";
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("BAG", a->bag, "The recorded flight (rosbag v2)")->required();
  cmd->add_option("--out", a->out, "Output run (asip-run/1)")->required();
  cmd->add_option("--odom-topic", a->odom, "nav_msgs/Odometry topic, in the scene's frame")
      ->capture_default_str();
  cmd->add_option("--status-topic", a->status, "asip_node's status topic (std_msgs/String)")
      ->capture_default_str();
  cmd->add_option("--plan-topic", a->plan, "asip_node's plan topic (std_msgs/String)")
      ->capture_default_str();
  cmd->callback([a] {
#ifdef ASIP_WITH_ROS
    const Run run = ros1::ImportBag(a->bag, {a->odom, a->status, a->plan});
    SaveRun(run, a->out);
    std::cout << fmt::format("{}: {} odometry samples over {:.1f} s, {} visits{}\nwrote {}\n",
                             a->bag, run.trajectory.size(), run.trajectory.back().t,
                             run.visits.size(), run.plan ? ", the plan" : ", no plan", a->out);
#else
    throw InputError(
        "import-bag: this asip was built without ROS 1 (roscpp, rosbag); scripts/install-deps "
        "installs it");
#endif
  });
}

}  // namespace asip::cli
