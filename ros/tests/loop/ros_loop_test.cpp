// The whole loop over ROS, as it runs on a vehicle: the test starts its own rosmaster and
// `roslaunch asip sim.launch` (the simulator node and the onboard planner) on a small scene
// with one hidden box, listens to the planner's status, the simulator's and the setpoints, and
// checks the mission against `asip simulate` on the same scene and plan. One case also records
// a bag and scores it through `asip import-bag`; another drops the odometry for 1 s mid-flight.
// Every process is started and stopped by the test. Real time: about a minute a case.
#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../ros_test_env.h"
#include "testing/files.h"

namespace asip::test {
namespace {

// A 7 x 5 m room, 2.5 m high, a block in the middle and a box the reference map lacks.
constexpr const char* kScene = R"({"format": "asip-scene/1", "wall_height": 2.5,
 "boundary": [[0,0],[7,0],[7,5],[0,5]],
 "walls": [{"points": [[3,2],[4,2],[4,3],[3,3]], "closed": true}],
 "obstacles": [{"min": [5.2, 1.0, 0.0], "max": [5.8, 1.6, 1.8]}],
 "start": [1.0, 1.0, 1.0]})";

// Mission and start-up time allowed [s].
constexpr double kMissionTimeout = 240.0;

class RosLoop : public ::testing::Test {
 protected:
  RosLoop() : dir_("ros_loop") {
    std::ofstream(P("scene.json")) << kScene;
    std::string ref = kScene;
    ref.replace(ref.find("\"obstacles\""), ref.find("\"start\"") - ref.find("\"obstacles\""),
                "\"obstacles\": [], ");
    std::ofstream(P("reference.json")) << ref;
    ::setenv("ROS_PACKAGE_PATH", ASIP_ROS_PACKAGE_PATH, 1);
  }

  std::string P(const std::string& name) const { return dir_.File(name); }

  // Runs the program; its exit status, stdout in out_.
  int Asip(const std::string& args) {
    const std::string cmd = std::string(ASIP_BIN) + " " + args + " >" + P("out.txt") + " 2>&1";
    const int raw = std::system(cmd.c_str());
    out_ = Slurp(P("out.txt"));
    return WEXITSTATUS(raw);
  }
  // `asip evaluate --json` of a run in a scene: its coverage.
  double Coverage(const std::string& scene, const std::string& run) {
    EXPECT_EQ(Asip("evaluate " + scene + " " + run + " --json"), 0) << out_;
    return nlohmann::json::parse(out_).at("coverage").get<double>();
  }

  // What the test hears of the flight.
  struct Heard {
    std::vector<nlohmann::json> statuses;
    nlohmann::json sim;
    std::vector<double> setpoint_times;  // receipt times while flying [s]
  };

  // Launches the loop (extra roslaunch args), records a bag when `bag` is non-empty, and
  // listens until the planner is done (or the timeout).
  Heard Fly(const std::string& extra, const std::string& bag) {
    Heard h;
    RosMaster master(P("ros"));
    EXPECT_TRUE(master.up());
    int argc = 0;
    ros::init(argc, nullptr, "asip_loop_test",
              ros::init_options::NoSigintHandler | ros::init_options::AnonymousName);
    ros::NodeHandle nh;
    bool flying = false, done = false;
    ros::Subscriber st = nh.subscribe<std_msgs::String>(
        "/asip/status", 20, [&](const std_msgs::String::ConstPtr& m) {
          h.statuses.push_back(nlohmann::json::parse(m->data));
          const std::string s = h.statuses.back().at("state");
          flying = s != "idle" && s != "done" && s != "aborted";
          done = done || s == "done" || s == "aborted";
        });
    ros::Subscriber sim = nh.subscribe<std_msgs::String>(
        "/asip_sim/status", 5,
        [&](const std_msgs::String::ConstPtr& m) { h.sim = nlohmann::json::parse(m->data); });
    ros::Subscriber pose = nh.subscribe<geometry_msgs::PoseStamped>(
        "/setpoint/pose", 50, [&](const geometry_msgs::PoseStamped::ConstPtr&) {
          if (flying) h.setpoint_times.push_back(ros::WallTime::now().toSec());
        });
    std::unique_ptr<ChildProcess> recorder;
    if (!bag.empty()) {
      recorder = std::make_unique<ChildProcess>(std::vector<std::string>{
          "rosbag", "record", "-q", "-O", bag, "/odom", "/asip/status", "/asip/plan"});
    }
    ChildProcess launch({"roslaunch", "asip", "sim.launch", "scene:=" + P("scene.json"),
                         "reference:=" + P("reference.json"), "plan:=" + P("plan.json"),
                         "run_out:=" + P("ros_run.json"), extra});
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(kMissionTimeout);
    while (!done && std::chrono::steady_clock::now() < until && !launch.Ended()) {
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
    for (int i = 0; i < 50; ++i) {  // the simulator's last status
      ros::spinOnce();
      ros::WallDuration(0.02).sleep();
    }
    if (recorder) recorder->Stop();  // SIGINT: rosbag closes the bag
    launch.Stop();
    ros::shutdown();
    EXPECT_TRUE(done) << "the mission did not end within " << kMissionTimeout << " s";
    return h;
  }

  void PlanAndSimulate() {
    ASSERT_EQ(Asip("plan " + P("reference.json") + " --out " + P("plan.json")), 0) << out_;
    ASSERT_EQ(Asip("simulate " + P("scene.json") + " --plan " + P("plan.json") + " --out " +
                   P("inproc.json") + " --quiet"),
              0)
        << out_;
  }

  TempDir dir_;
  std::string out_;
};

TEST_F(RosLoop, FliesTheMissionAsInProcessAndItsBagScoresTheSame) {
  PlanAndSimulate();
  const Heard h = Fly("odom_gap_start_s:=-1", P("flight.bag"));
  ASSERT_FALSE(h.statuses.empty());
  const nlohmann::json& last = h.statuses.back();
  EXPECT_EQ(last.at("state"), "done");
  EXPECT_TRUE(last.at("skipped").empty()) << last.dump();
  EXPECT_EQ(h.sim.at("collisions"), 0) << h.sim.dump();
  // True-world coverage within 2 points of the in-process flight.
  const double in_process = Coverage(P("scene.json"), P("inproc.json"));
  const double over_ros = Coverage(P("scene.json"), P("ros_run.json"));
  EXPECT_NEAR(over_ros, in_process, 0.02);
  // Setpoints at the control rate, 10 Hz +- 10 %, as heard by a subscriber.
  ASSERT_GT(h.setpoint_times.size(), 100u);
  const double rate =
      (h.setpoint_times.size() - 1) / (h.setpoint_times.back() - h.setpoint_times.front());
  EXPECT_NEAR(rate, 10.0, 1.0);
  // The planner's own timing figures (reported, not asserted: the machine is shared).
  RecordProperty("control_p99_ms", std::to_string(last.at("control_p99_ms").get<double>()));
  RecordProperty("round_trip_median_ms",
                 std::to_string(last.at("round_trip_median_ms").get<double>()));
  std::cout << "loop: coverage " << over_ros << " (in process " << in_process << "), rate " << rate
            << " Hz, control p99 " << last.at("control_p99_ms") << " ms, round trip "
            << last.at("round_trip_median_ms") << " ms\n";
  // The bag: imported and evaluated, the live coverage (of the reference map) within 1 point.
  ASSERT_EQ(Asip("import-bag " + P("flight.bag") + " --out " + P("imported.json")), 0) << out_;
  EXPECT_NEAR(Coverage(P("reference.json"), P("imported.json")), last.at("coverage").get<double>(),
              0.01);
  EXPECT_NEAR(Coverage(P("scene.json"), P("imported.json")), over_ros, 0.01);
}

TEST_F(RosLoop, LostOdometryBrakesAndHoldsThenTheMissionCompletes) {
  PlanAndSimulate();
  const Heard h = Fly("odom_gap_start_s:=8", "");
  bool held = false;
  for (const nlohmann::json& s : h.statuses) {
    held = held || (s.at("state") == "holding" &&
                    s.at("reason").get<std::string>().rfind("odometry is", 0) == 0);
  }
  EXPECT_TRUE(held) << "no holding status for the odometry dropout";
  ASSERT_FALSE(h.statuses.empty());
  EXPECT_EQ(h.statuses.back().at("state"), "done");
  EXPECT_TRUE(h.statuses.back().at("skipped").empty()) << h.statuses.back().dump();
  EXPECT_EQ(h.sim.at("collisions"), 0) << h.sim.dump();
}

}  // namespace
}  // namespace asip::test
