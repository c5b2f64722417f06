// Exports: CSV rows and header, QGroundControl .plan read back to 1 cm and the compass
// heading convention, JSON re-serialisation.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

#include "formats/export_csv.h"
#include "formats/export_qgc.h"
#include "formats/json_util.h"
#include "formats/plan_json.h"

namespace asip {
namespace {

Plan SmallPlan() {
  Plan p;
  p.method = "test";
  p.viewpoints = {{0, 0, 0, {2, 2, 1}, 0.0, 0.0},
                  {1, 0, 0, {30, -40, 1.5}, kPi / 2, 0.0},
                  {2, 1, 1, {-25, 12, 2.0}, -2.0, 0.0}};
  // From the start through a transit corner to every viewpoint.
  p.path = {{1, 1, 1}, {2, 2, 1}, {20, 0, 1.2}, {30, -40, 1.5}, {-25, 12, 2.0}};
  return p;
}

TEST(Export, HeadingIsClockwiseFromNorth) {
  EXPECT_DOUBLE_EQ(YawToHeadingDeg(0.0), 90.0);          // east
  EXPECT_DOUBLE_EQ(YawToHeadingDeg(kPi / 2), 0.0);       // north
  EXPECT_NEAR(YawToHeadingDeg(kPi), 270.0, 1e-12);       // west
  EXPECT_NEAR(YawToHeadingDeg(-kPi / 2), 180.0, 1e-12);  // south
  EXPECT_NEAR(YawToHeadingDeg(DegToRad(135)), 315.0, 1e-12);
}

TEST(Export, CsvHasHeaderAndOneRowPerViewpointOrSample) {
  const std::string csv = PlanToCsv(SmallPlan());
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,x,y,z,yaw");
  std::getline(in, line);
  EXPECT_EQ(line, "0,2.000,2.000,1.000,0.000000");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  asip::Run run;
  run.trajectory = {{0.0, {1, 1, 1}, {0, 0, 0}, 0.5}, {0.1, {1.1, 1, 1}, {1, 0, 0}, 0.5}};
  const std::string r = RunToCsv(run, GeoOrigin{47.0, 8.0, 400.0});
  EXPECT_EQ(r.substr(0, r.find('\n')), "t,x,y,z,yaw,lat,lon,alt_rel,heading_deg");
  EXPECT_EQ(std::count(r.begin(), r.end(), '\n'), 3);
  EXPECT_NE(r.find(",61.35\n"), std::string::npos) << r;  // 90 - 28.65 deg
}

TEST(Export, QgcPlanRoundTripsToOneCentimetre) {
  const GeoOrigin origin{47.397742, 8.545594, 488.0};
  const Plan plan = SmallPlan();
  const std::string text = PlanToQgc(plan, origin);
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["fileType"], "Plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["groundStation"], "asip");
  EXPECT_TRUE(j.contains("geoFence"));
  EXPECT_TRUE(j.contains("rallyPoints"));
  EXPECT_DOUBLE_EQ(j["mission"]["plannedHomePosition"][0].get<double>(), origin.lat_deg);
  const auto& items = j["mission"]["items"];
  ASSERT_EQ(items.size(), plan.path.size());  // take-off at the start, then the path
  EXPECT_EQ(items[0]["command"], 22);
  for (size_t i = 0; i < items.size(); ++i) {
    EXPECT_EQ(items[i]["doJumpId"], static_cast<int>(i) + 1);
    EXPECT_EQ(items[i]["frame"], 3);
    EXPECT_EQ(items[i]["type"], "SimpleItem");
    if (i > 0) {
      EXPECT_EQ(items[i]["command"], 16);
    }
  }
  EXPECT_TRUE(items[2]["params"][3].is_null());                 // transit corner: no heading
  EXPECT_NEAR(items[3]["params"][3].get<double>(), 0.0, 1e-9);  // yaw pi/2: north

  const std::vector<QgcItem> back = ReadQgcPlan(text, "x.plan");
  ASSERT_EQ(back.size(), items.size());
  EXPECT_LT((back[0].p - plan.path[0]).norm(), 0.01);
  for (size_t i = 1; i < plan.path.size(); ++i) {
    EXPECT_LT((back[i].p - plan.path[i]).norm(), 0.01) << i;
  }
  // Viewpoints carry their yaw through the heading convention and back.
  EXPECT_TRUE(back[1].has_yaw);
  EXPECT_FALSE(back[2].has_yaw);
  EXPECT_NEAR(WrapAngle(back[1].yaw - plan.viewpoints[0].yaw), 0.0, 1e-9);
  EXPECT_NEAR(WrapAngle(back[4].yaw - plan.viewpoints[2].yaw), 0.0, 1e-9);
  // North is +y: the viewpoint 40 m south of the origin is at a lower latitude.
  EXPECT_LT(items[3]["params"][4].get<double>(), origin.lat_deg);

  EXPECT_THROW(ReadQgcPlan(R"({"fileType": "Plan", "mission": {}})", "y.plan"), InputError);
}

TEST(Export, QgcRunIsThinnedByDistance) {
  asip::Run run;
  for (int i = 0; i <= 100; ++i)
    run.trajectory.push_back({0.1 * i, {0.05 * i, 0, 1}, Vec3::Zero(), 0.0});
  const auto back = ReadQgcPlan(RunToQgc(run, {10, 20, 0}), "r.plan");
  ASSERT_EQ(back.size(), 11u);  // take-off, then every 0.5 m up to 5 m
  EXPECT_LT((back.back().p - Vec3(5, 0, 1)).norm(), 0.01);
}

TEST(Export, GeoOriginParsing) {
  const GeoOrigin o = ParseGeoOrigin("47.5,8.25,400");
  EXPECT_DOUBLE_EQ(o.lon_deg, 8.25);
  EXPECT_THROW(ParseGeoOrigin("47.5,8.25"), InputError);
  EXPECT_THROW(ParseGeoOrigin("95,8,0"), InputError);
  EXPECT_THROW(ParseGeoOrigin("a,b,c"), InputError);
}

TEST(Export, JsonIsThePlanAgain) {
  const Plan p = SmallPlan();
  const Plan q = PlanFromJson(ParseJson(DumpPretty(PlanToJson(p)), "p.json"));
  ASSERT_EQ(q.viewpoints.size(), 3u);
  EXPECT_EQ(q.path.size(), p.path.size());
  EXPECT_DOUBLE_EQ(q.viewpoints[2].yaw, -2.0);
}

}  // namespace
}  // namespace asip
