// ROS 1 messages <-> asip library types: the one place where the adapter's nodes and the bag
// import translate. Frames follow REP 103 / 105 (x forward, y left, z up; a world-fixed frame
// for poses, the body frame for an Odometry's twist).
#pragma once

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <trajectory_msgs/MultiDOFJointTrajectory.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sensing/depth_camera.h"
#include "sensing/lidar.h"
#include "world/plan.h"

namespace asip::ros1 {

/// A vehicle state read from odometry: time (s, the message stamp), position (m) and velocity
/// (m/s) in the odometry's world frame, the full attitude, and its yaw (rad, from +x toward +y).
struct OdomState {
  double t = 0.0;
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  double yaw = 0.0;
};

/// Yaw of an attitude: the heading of its body x axis projected on the horizontal plane (rad).
double YawOf(const Eigen::Quaterniond& q);
/// The attitude of a level body with the given yaw (rad).
Eigen::Quaterniond LevelAttitude(double yaw);

/// Reads an Odometry: pose as given, the twist (body frame, REP 105) rotated into the world
/// frame. Throws std::runtime_error for a non-finite value or a quaternion far from unit length.
OdomState FromOdometry(const nav_msgs::Odometry& msg);
/// The Odometry of a level vehicle in state s (twist in the body frame, REP 105).
nav_msgs::Odometry ToOdometry(const OdomState& s, const std::string& world_frame,
                              const std::string& body_frame);

/// The points of a PointCloud2 with float32 or float64 fields x, y, z (any point step, any
/// further fields), mapped by sensor_to_world; non-finite points are dropped. Throws
/// std::runtime_error naming what is missing for a cloud without x, y, z or with a data size
/// that disagrees with its width, height and steps.
std::vector<Vec3> CloudPoints(const sensor_msgs::PointCloud2& msg,
                              const Eigen::Isometry3d& sensor_to_world);
/// A sweep of returns for the live map: the points of msg (in the world frame through
/// sensor_to_world), the sensor origin, every point a hit; points nearer than range_min_m or
/// beyond range_max_m from the origin are dropped.
Scan ScanFromCloud(const sensor_msgs::PointCloud2& msg, const Eigen::Isometry3d& sensor_to_world,
                   double range_min_m, double range_max_m);
/// A PointCloud2 (fields x, y, z as float32, unorganised) of the hits of scan, expressed in the
/// frame `frame` through world_to_frame.
sensor_msgs::PointCloud2 CloudFromScan(const Scan& scan, const Eigen::Isometry3d& world_to_frame,
                                       const std::string& frame, double stamp_s);

/// Pinhole intrinsics of a depth image (pixels).
struct Intrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
  int width = 0, height = 0;
};
/// The intrinsics of a CameraInfo (its K matrix); throws std::runtime_error for a zero focal
/// length or a zero image size.
Intrinsics FromCameraInfo(const sensor_msgs::CameraInfo& msg);
/// A sweep from a depth image (16UC1 in millimetres or 32FC1 in metres, depth along the optical
/// axis, REP 103 optical frame: z forward, x right, y down) taken at camera_to_world. Zero and
/// non-finite depths carry no information and are dropped; depths outside [range_min_m,
/// range_max_m] likewise. Every `stride`-th pixel in each direction is used. Throws
/// std::runtime_error for another encoding or a size that disagrees with the intrinsics.
Scan ScanFromDepthImage(const sensor_msgs::Image& msg, const Intrinsics& k,
                        const Eigen::Isometry3d& camera_to_world, double range_min_m,
                        double range_max_m, int stride = 1);

/// The intrinsics of a simulated depth camera's pixel grid (DepthPixelDirections) with pixel
/// centres at integer coordinates, as CameraInfo has them: fx = width / (2 tan(hfov / 2)),
/// cx = width / 2 - 1/2, and the same for y.
Intrinsics IntrinsicsOf(const DepthCameraModel& m);
/// A CameraInfo of the intrinsics (plumb bob, no distortion).
sensor_msgs::CameraInfo ToCameraInfo(const Intrinsics& k, const std::string& frame, double stamp_s);
/// The optical frame (REP 103: z forward, x right, y down) of a camera looking along the body
/// x axis of pose (yaw, pitch up positive), as camera_to_world.
Eigen::Isometry3d OpticalToWorld(const CameraPose& pose);
/// A level body frame at p with the given yaw, as body_to_world.
Eigen::Isometry3d BodyToWorldFrame(const Vec3& p, double yaw);
/// A transform message as an isometry (child frame to parent frame), and back.
Eigen::Isometry3d FromTransform(const geometry_msgs::Transform& msg);
geometry_msgs::TransformStamped ToTransformStamped(const Eigen::Isometry3d& child_to_parent,
                                                   const std::string& parent,
                                                   const std::string& child, double stamp_s);
/// A 32FC1 depth image (metres along the optical axis, 0 where no return) of the hits of scan
/// seen from the optical frame camera_to_world: each hit lands in the pixel its ray passes
/// through; hits outside the image are dropped.
sensor_msgs::Image DepthImageFromScan(const Scan& scan, const Intrinsics& k,
                                      const Eigen::Isometry3d& camera_to_world,
                                      const std::string& frame, double stamp_s);

/// A setpoint of a timed reference sample, as mavros' setpoint_position / setpoint_velocity take
/// them (world frame, level attitude at the sample's yaw).
geometry_msgs::PoseStamped ToPoseSetpoint(const TrajectorySample& s, const std::string& frame,
                                          double stamp_s);
geometry_msgs::TwistStamped ToTwistSetpoint(const TrajectorySample& s, double yaw_rate,
                                            const std::string& frame, double stamp_s);
/// The timed reference as a trajectory message (one point per sample, time from the first).
trajectory_msgs::MultiDOFJointTrajectory ToTrajectory(const std::vector<TrajectorySample>& ref,
                                                      const std::string& frame, double stamp_s);
/// A polyline with the yaw of each vertex (a plan's viewpoints, or its path with yaw 0).
nav_msgs::Path ToPath(const std::vector<Vec3>& points, const std::vector<double>& yaws,
                      const std::string& frame, double stamp_s);

}  // namespace asip::ros1
