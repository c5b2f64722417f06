// `asip import-bag` end to end: a simulated run replayed into a bag (odometry at the run's
// samples, statuses with its visits, the plan) scores as the run itself under `asip evaluate`.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include <cstdlib>
#include <nlohmann/json.hpp>

#include "conversions.h"
#include "formats/plan_json.h"
#include "testing/files.h"

namespace asip::ros1 {
namespace {

class ImportBagCli : public ::testing::Test {
 protected:
  ImportBagCli() : dir_("import_bag_cli") {}

  // Runs the program with args; returns its exit status, stdout and stderr in out_ and err_.
  int Asip(const std::string& args) {
    const std::string cmd =
        std::string(ASIP_BIN) + " " + args + " >" + P("out.txt") + " 2>" + P("err.txt");
    const int raw = std::system(cmd.c_str());
    out_ = test::Slurp(P("out.txt"));
    err_ = test::Slurp(P("err.txt"));
    return WEXITSTATUS(raw);
  }
  std::string P(const std::string& name) const { return dir_.File(name); }

  test::TempDir dir_;
  std::string out_, err_;
};

// The run's trajectory as odometry, one status per sample listing the viewpoints visited by
// then, and the plan on its topic.
void ReplayIntoBag(const asip::Run& run, const std::string& path) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Write);
  const double t0 = 1000.0;  // a bag's clock does not start at zero
  std_msgs::String plan;
  plan.data = PlanToJson(*run.plan).dump();
  bag.write("/asip/plan", ros::Time(t0), plan);
  size_t next_visit = 0;
  std::vector<int> visited;
  for (const TrajectorySample& s : run.trajectory) {
    OdomState o;
    o.t = t0 + s.t;
    o.p = s.p;
    o.v = s.v;
    o.yaw = s.yaw;
    bag.write("/odom", ros::Time(o.t), ToOdometry(o, "map", "base_link"));
    while (next_visit < run.visits.size() && run.visits[next_visit].t <= s.t) {
      visited.push_back(run.visits[next_visit++].viewpoint);
    }
    std_msgs::String status;
    status.data = nlohmann::json{
        {"format", "asip-status/1"},
        {"state", &s == &run.trajectory.back() ? "done" : "flying"},
        {"visited",
         visited}}.dump();
    bag.write("/asip/status", ros::Time(o.t), status);
  }
  bag.close();
}

TEST_F(ImportBagCli, AReplayedRunScoresAsTheRunItself) {
  const std::string scene = dir_.Write("room.json", R"({"format": "asip-scene/1",
    "wall_height": 2.5, "boundary": [[0,0],[8,0],[8,5],[0,5]], "walls": [],
    "obstacles": [{"min": [3.5, 2.0, 0], "max": [4.5, 3.0, 1.5]}], "start": [1.0, 1.0, 1.0]})");
  ASSERT_EQ(Asip("plan " + scene + " --out " + P("plan.json")), 0) << err_;
  ASSERT_EQ(Asip("simulate " + scene + " --plan " + P("plan.json") + " --out " + P("run.json")), 0)
      << err_;
  const PlanOrRun pr = LoadPlanOrRun(P("run.json"));
  const asip::Run& run = std::get<asip::Run>(pr);
  ReplayIntoBag(run, P("flight.bag"));

  ASSERT_EQ(Asip("import-bag " + P("flight.bag") + " --out " + P("imported.json")), 0) << err_;
  EXPECT_NE(out_.find("visits, the plan"), std::string::npos) << out_;
  ASSERT_EQ(Asip("evaluate " + scene + " " + P("run.json") + " --json"), 0) << err_;
  const nlohmann::json live = nlohmann::json::parse(out_);
  ASSERT_EQ(Asip("evaluate " + scene + " " + P("imported.json") + " --json"), 0) << err_;
  const nlohmann::json imported = nlohmann::json::parse(out_);
  EXPECT_NEAR(imported["coverage"].get<double>(), live["coverage"].get<double>(), 0.01);
  EXPECT_NEAR(imported["length_m"].get<double>(), live["length_m"].get<double>(), 1e-3);
  EXPECT_EQ(imported["n_visits"], live["n_visits"]);
  EXPECT_NEAR(imported["duration_s"].get<double>(), live["duration_s"].get<double>(), 1e-3);
}

TEST_F(ImportBagCli, BadInputIsOneLineAndWritesNothing) {
  const std::string text = dir_.Write("notabag.bag", "not a bag");
  EXPECT_EQ(Asip("import-bag " + text + " --out " + P("run.json")), 2);
  EXPECT_EQ(err_.rfind("asip: " + text + ": not a readable ROS bag (", 0), 0u) << err_;
  EXPECT_EQ(std::count(err_.begin(), err_.end(), '\n'), 1) << err_;
  EXPECT_EQ(test::Slurp(P("run.json")), "");
}

}  // namespace
}  // namespace asip::ros1
