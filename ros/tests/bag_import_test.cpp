// The bag import on bags written here: the mission window from the statuses, visits, the plan,
// velocities from positions when the twist is unset, and the errors of bad bags.
#include "bag_import.h"

#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "conversions.h"
#include "formats/plan_json.h"
#include "testing/errors.h"
#include "testing/files.h"

namespace asip::ros1 {
namespace {

std_msgs::String Text(const std::string& s) {
  std_msgs::String m;
  m.data = s;
  return m;
}

std::string Status(const std::string& state, const std::vector<int>& visited) {
  return nlohmann::json{{"format", "asip-status/1"}, {"state", state}, {"visited", visited}}.dump();
}

// A flight along +x at 1 m/s from t = 100 s, odometry at 10 Hz for 6 s; the mission starts at
// t = 101 and ends at t = 105; viewpoints 7 and 3 are visited at t = 102 and 104.
void WriteFlight(const std::string& path, bool with_twist) {
  rosbag::Bag bag;
  bag.open(path, rosbag::bagmode::Write);
  Plan plan;
  plan.method = "asip";
  plan.settings["camera"] = {{"hfov_deg", 60.0}};
  plan.viewpoints = {{7, -1, -1, Vec3(2, 0, 1), 0.0, 0.0}, {3, -1, -1, Vec3(4, 0, 1), 0.0, 0.0}};
  bag.write("/asip/plan", ros::Time(100.0), Text(PlanToJson(plan).dump()));
  for (int i = 0; i <= 60; ++i) {
    const double t = 100.0 + 0.1 * i;
    OdomState s;
    s.t = t;
    s.p = Vec3(t - 100.0, 0, 1);
    s.v = with_twist ? Vec3(1, 0, 0) : Vec3::Zero();
    s.yaw = 0.1 * i;
    bag.write("/odom", ros::Time(t), ToOdometry(s, "map", "base_link"));
  }
  bag.write("/asip/status", ros::Time(100.5), Text(Status("idle", {})));
  bag.write("/asip/status", ros::Time(101.0), Text(Status("flying", {})));
  bag.write("/asip/status", ros::Time(102.0), Text(Status("flying", {7})));
  bag.write("/asip/status", ros::Time(104.0), Text(Status("flying", {7, 3})));
  bag.write("/asip/status", ros::Time(105.0), Text(Status("done", {7, 3})));
  bag.close();
}

TEST(BagImport, TheMissionWindowVisitsAndPlanComeFromTheStatuses) {
  test::TempDir dir("bag_import");
  const std::string bag = dir.File("flight.bag");
  WriteFlight(bag, true);
  const asip::Run run = ImportBag(bag);
  ASSERT_EQ(run.trajectory.size(), 41u);  // 101.0 .. 105.0 at 10 Hz
  EXPECT_NEAR(run.trajectory.front().t, 0.0, 1e-9);
  EXPECT_NEAR(run.trajectory.back().t, 4.0, 1e-6);
  EXPECT_NEAR(run.trajectory.front().p.x(), 1.0, 1e-6);
  EXPECT_NEAR(run.trajectory[5].v.x(), 1.0, 1e-9);
  ASSERT_EQ(run.visits.size(), 2u);
  EXPECT_EQ(run.visits[0].viewpoint, 7);
  EXPECT_NEAR(run.visits[0].t, 1.0, 1e-6);
  EXPECT_NEAR(run.visits[0].yaw, 2.0, 1e-6);  // the odometry's yaw at t = 102
  EXPECT_EQ(run.visits[1].viewpoint, 3);
  ASSERT_TRUE(run.plan.has_value());
  EXPECT_EQ(run.plan->viewpoints.size(), 2u);
  EXPECT_EQ(run.settings["camera"]["hfov_deg"], 60.0);
  EXPECT_EQ(run.settings["source"]["bag"], bag);
  EXPECT_NEAR(run.metrics["duration_s"].get<double>(), 4.0, 1e-6);
}

TEST(BagImport, VelocitiesComeFromPositionsWhenTheTwistIsUnset) {
  test::TempDir dir("bag_import_twist");
  const std::string bag = dir.File("flight.bag");
  WriteFlight(bag, false);
  const asip::Run run = ImportBag(bag);
  for (const TrajectorySample& s : run.trajectory) EXPECT_NEAR(s.v.x(), 1.0, 1e-6);
}

TEST(BagImport, WithoutStatusesTheWholeOdometryIsTheRun) {
  test::TempDir dir("bag_import_nostatus");
  const std::string bag = dir.File("flight.bag");
  WriteFlight(bag, true);
  const asip::Run run = ImportBag(bag, {"/odom", "/no_status", "/no_plan"});
  EXPECT_EQ(run.trajectory.size(), 61u);
  EXPECT_TRUE(run.visits.empty());
  EXPECT_FALSE(run.plan.has_value());
}

TEST(BagImport, BadBagsGetOneLineErrors) {
  test::TempDir dir("bag_import_errors");
  const std::string text = dir.Write("notabag.bag", "hello");
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] {
              ImportBag(text);
            }).rfind(text + ": not a readable ROS bag (", 0),
            0u);
  const std::string bag = dir.File("flight.bag");
  WriteFlight(bag, true);
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ImportBag(bag, {"/other"}); }),
            bag + ": no nav_msgs/Odometry on topic /other");
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ImportBag(bag, {"/asip/status"}); }),
            bag + ": topic /asip/status holds std_msgs/String, not nav_msgs/Odometry");

  rosbag::Bag b;
  const std::string bad = dir.File("badstatus.bag");
  b.open(bad, rosbag::bagmode::Write);
  OdomState s;
  b.write("/odom", ros::Time(1.0), ToOdometry(s, "map", "base_link"));
  b.write("/asip/status", ros::Time(1.0), Text("{\"visited\": []}"));
  b.close();
  EXPECT_EQ(test::OneLineErrorText<InputError>([&] { ImportBag(bad); }),
            bad + ": /asip/status message 0: not an asip-status/1 object with a state");
}

}  // namespace
}  // namespace asip::ros1
