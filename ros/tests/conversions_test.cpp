// The message conversions against hand-computed values: odometry frames, clouds with other
// layouts, depth images in both encodings, setpoints.
#include "conversions.h"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>

#include "testing/errors.h"
#include "testing/scenes.h"

namespace asip::ros1 {
namespace {

TEST(RosConversions, YawAndLevelAttitudeAreInverse) {
  for (double yaw : {0.0, 0.5, -2.0, 3.0}) EXPECT_NEAR(YawOf(LevelAttitude(yaw)), yaw, 1e-12);
  // A body pitched down by 30 degrees still heads along its yaw.
  const Eigen::Quaterniond q = LevelAttitude(1.0) * Eigen::AngleAxisd(0.5, Vec3::UnitY());
  EXPECT_NEAR(YawOf(q), 1.0, 1e-12);
}

TEST(RosConversions, OdometryTwistIsRotatedFromTheBodyFrame) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time(12.5);
  m.pose.pose.position.x = 1.0;
  m.pose.pose.position.y = 2.0;
  m.pose.pose.position.z = 1.5;
  const Eigen::Quaterniond q = LevelAttitude(kPi / 2);
  m.pose.pose.orientation.w = q.w();
  m.pose.pose.orientation.z = q.z();
  m.twist.twist.linear.x = 0.8;  // forward in the body frame = +y in the world
  const OdomState s = FromOdometry(m);
  EXPECT_DOUBLE_EQ(s.t, 12.5);
  EXPECT_TRUE(s.p.isApprox(Vec3(1, 2, 1.5)));
  EXPECT_NEAR(s.v.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.v.y(), 0.8, 1e-12);
  EXPECT_NEAR(s.yaw, kPi / 2, 1e-12);

  const OdomState back = FromOdometry(ToOdometry(s, "map", "base_link"));
  EXPECT_TRUE(back.v.isApprox(s.v, 1e-12));
  EXPECT_NEAR(back.yaw, s.yaw, 1e-12);
}

TEST(RosConversions, OdometryRefusesABadQuaternionAndNaN) {
  nav_msgs::Odometry m;  // all zero: the quaternion has length 0
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { FromOdometry(m); }),
            "Odometry: orientation quaternion of length 0.000, not unit");
  m.pose.pose.orientation.w = 1.0;
  m.pose.pose.position.x = std::nan("");
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { FromOdometry(m); }),
            "Odometry: not a finite number");
}

// A cloud of float64 x, y, z at offsets 8, 0, 16 with an intensity field between and padding:
// the reader must follow the fields, not assume a layout.
sensor_msgs::PointCloud2 OddLayoutCloud(const std::vector<Vec3>& pts) {
  sensor_msgs::PointCloud2 m;
  auto field = [&](const char* name, uint32_t offset, uint8_t type) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = offset;
    f.datatype = type;
    f.count = 1;
    m.fields.push_back(f);
  };
  field("y", 0, sensor_msgs::PointField::FLOAT64);
  field("x", 8, sensor_msgs::PointField::FLOAT64);
  field("z", 16, sensor_msgs::PointField::FLOAT64);
  field("intensity", 24, sensor_msgs::PointField::FLOAT32);
  m.point_step = 32;
  m.height = 1;
  m.width = static_cast<uint32_t>(pts.size());
  m.row_step = m.width * m.point_step;
  m.data.assign(m.row_step, 0);
  for (size_t i = 0; i < pts.size(); ++i) {
    const double xyz[3] = {pts[i].y(), pts[i].x(), pts[i].z()};
    std::memcpy(m.data.data() + i * 32, xyz, 24);
  }
  return m;
}

TEST(RosConversions, CloudPointsFollowTheFieldsAndTheTransform) {
  const sensor_msgs::PointCloud2 m =
      OddLayoutCloud({{1, 0, 0}, {0, 2, 0}, {std::nan(""), 0, 0}, {0, 0, 3}});
  Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
  tf.translate(Vec3(10, 0, 1)).rotate(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
  const std::vector<Vec3> pts = CloudPoints(m, tf);
  ASSERT_EQ(pts.size(), 3u);  // the NaN point is dropped
  EXPECT_TRUE(pts[0].isApprox(Vec3(10, 1, 1), 1e-12));
  EXPECT_TRUE(pts[1].isApprox(Vec3(8, 0, 1), 1e-12));
  EXPECT_TRUE(pts[2].isApprox(Vec3(10, 0, 4), 1e-12));

  const Scan scan = ScanFromCloud(m, tf, 1.5, 2.5);  // keeps only the point at range 2
  EXPECT_TRUE(scan.origin.isApprox(Vec3(10, 0, 1)));
  ASSERT_EQ(scan.points.size(), 1u);
  EXPECT_TRUE(scan.points[0].isApprox(Vec3(8, 0, 1), 1e-12));
  EXPECT_EQ(scan.hit[0], 1);
}

TEST(RosConversions, CloudRoundTripsThroughAScan) {
  Scan scan;
  scan.points = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
  scan.hit = {1, 0, 1};  // the miss is not a point of the cloud
  const sensor_msgs::PointCloud2 m =
      CloudFromScan(scan, Eigen::Isometry3d::Identity(), "lidar", 3.0);
  EXPECT_EQ(m.header.frame_id, "lidar");
  const std::vector<Vec3> pts = CloudPoints(m, Eigen::Isometry3d::Identity());
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_TRUE(pts[1].isApprox(Vec3(7, 8, 9), 1e-6));
}

TEST(RosConversions, CloudErrorsNameWhatIsWrong) {
  sensor_msgs::PointCloud2 m = OddLayoutCloud({{1, 0, 0}});
  m.data.resize(10);
  EXPECT_EQ(
      test::ErrorText<std::runtime_error>([&] { CloudPoints(m, Eigen::Isometry3d::Identity()); }),
      "PointCloud2: 10 bytes of data for 1 x 1 points of 32 bytes (row step 32)");
  m.fields.erase(m.fields.begin());
  EXPECT_EQ(
      test::ErrorText<std::runtime_error>([&] { CloudPoints(m, Eigen::Isometry3d::Identity()); }),
      "PointCloud2 has no field y");
}

sensor_msgs::Image DepthImage(const std::string& encoding, int w, int h) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = w;
  m.height = h;
  m.step = w * (encoding == sensor_msgs::image_encodings::TYPE_32FC1 ? 4 : 2);
  m.data.assign(static_cast<size_t>(m.step) * h, 0);
  return m;
}

TEST(RosConversions, DepthImagePixelsLiftThroughThePinhole) {
  const Intrinsics k{100.0, 100.0, 1.5, 1.0, 4, 3};
  sensor_msgs::Image m = DepthImage(sensor_msgs::image_encodings::TYPE_16UC1, 4, 3);
  const uint16_t d = 2000;  // 2 m at pixel (u=3, v=2): x = 1.5 / 100 * 2, y = 1 / 100 * 2
  std::memcpy(m.data.data() + 2 * m.step + 3 * 2, &d, 2);
  Scan s = ScanFromDepthImage(m, k, Eigen::Isometry3d::Identity(), 0.3, 4.0);
  EXPECT_EQ(s.rays_cast, 12);
  ASSERT_EQ(s.points.size(), 1u);  // zero depths carry no information
  EXPECT_TRUE(s.points[0].isApprox(Vec3(0.03, 0.02, 2.0), 1e-12));

  sensor_msgs::Image f = DepthImage(sensor_msgs::image_encodings::TYPE_32FC1, 4, 3);
  const float df[2] = {1.25f, std::nanf("")};
  std::memcpy(f.data.data() + 4, df, 8);  // pixels (1, 0) and (2, 0)
  s = ScanFromDepthImage(f, k, Eigen::Isometry3d::Identity(), 0.3, 4.0);
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_TRUE(s.points[0].isApprox(Vec3(-0.5 / 100 * 1.25, -1.0 / 100 * 1.25, 1.25), 1e-7));
}

// A simulated depth frame, written as an image through the camera's intrinsics and read back,
// gives the same returns: every pixel's ray passes through its own pixel centre.
TEST(RosConversions, SimulatedDepthFramesRoundTripThroughAnImage) {
  const RayCaster world = BuildSensorWorld(test::RectRoom(6, 4), WorldKind::kTrue);
  DepthCameraModel model;
  model.width = 16;
  model.height = 12;
  for (const double pitch : {0.0, -0.5 * kPi}) {
    const CameraPose pose{Vec3(2.0, 1.5, 1.2), 0.7, pitch};
    const Scan scan = SimulateDepth(world, pose, model);
    const Intrinsics k = IntrinsicsOf(model);
    EXPECT_NEAR(k.cx, 7.5, 1e-12);
    EXPECT_NEAR(FromCameraInfo(ToCameraInfo(k, "cam", 1.0)).fx, k.fx, 1e-12);
    const Eigen::Isometry3d cam = OpticalToWorld(pose);
    const Scan back = ScanFromDepthImage(DepthImageFromScan(scan, k, cam, "cam", 1.0), k, cam,
                                         model.range_min_m, model.range_max_m);
    std::vector<Vec3> hits;
    for (size_t i = 0; i < scan.points.size(); ++i) {
      if (scan.hit[i]) hits.push_back(scan.points[i]);
    }
    ASSERT_EQ(back.points.size(), hits.size()) << pitch;
    for (size_t i = 0; i < hits.size(); ++i) {
      EXPECT_LT((back.points[i] - hits[i]).norm(), 1e-5) << i;  // float32 depths
    }
    EXPECT_LT((back.origin - pose.p).norm(), 1e-12);
  }
}

TEST(RosConversions, DepthImageErrors) {
  const Intrinsics k{100.0, 100.0, 1.5, 1.0, 4, 3};
  sensor_msgs::Image m = DepthImage("rgb8", 4, 3);
  EXPECT_EQ(test::ErrorText<std::runtime_error>(
                [&] { ScanFromDepthImage(m, k, Eigen::Isometry3d::Identity(), 0.3, 4.0); }),
            "depth image: encoding rgb8 (expected 16UC1 or 32FC1)");
  m = DepthImage(sensor_msgs::image_encodings::TYPE_16UC1, 5, 3);
  EXPECT_EQ(test::ErrorText<std::runtime_error>(
                [&] { ScanFromDepthImage(m, k, Eigen::Isometry3d::Identity(), 0.3, 4.0); }),
            "depth image: 5 x 3 px, step 10, 30 bytes; the camera info says 4 x 3 px");
  sensor_msgs::CameraInfo info;
  info.width = 640;
  info.height = 480;
  EXPECT_EQ(test::ErrorText<std::runtime_error>([&] { FromCameraInfo(info); }),
            "CameraInfo: focal length fx = 0, fy = 0");
}

TEST(RosConversions, SetpointsCarryTheReferenceSample) {
  TrajectorySample s{4.0, Vec3(1, 2, 3), Vec3(0.5, -0.5, 0.1), -kPi / 2};
  const geometry_msgs::PoseStamped p = ToPoseSetpoint(s, "map", 10.0);
  EXPECT_EQ(p.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(p.header.stamp.toSec(), 10.0);
  EXPECT_DOUBLE_EQ(p.pose.position.z, 3.0);
  const auto& o = p.pose.orientation;
  EXPECT_NEAR(YawOf(Eigen::Quaterniond(o.w, o.x, o.y, o.z)), -kPi / 2, 1e-12);
  const geometry_msgs::TwistStamped t = ToTwistSetpoint(s, 0.3, "map", 10.0);
  EXPECT_DOUBLE_EQ(t.twist.linear.y, -0.5);
  EXPECT_DOUBLE_EQ(t.twist.angular.z, 0.3);

  const auto traj = ToTrajectory({s, {5.5, Vec3(2, 2, 3), Vec3::Zero(), 0.0}}, "map", 10.0);
  ASSERT_EQ(traj.points.size(), 2u);
  EXPECT_DOUBLE_EQ(traj.points[1].time_from_start.toSec(), 1.5);
  EXPECT_DOUBLE_EQ(traj.points[1].transforms[0].translation.x, 2.0);
  const nav_msgs::Path path = ToPath({{0, 0, 1}, {1, 0, 1}}, {0.0}, "map", 0.0);
  ASSERT_EQ(path.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(path.poses[1].pose.position.x, 1.0);
}

}  // namespace
}  // namespace asip::ros1
