// ROS 1 messages <-> asip library types (see conversions.h).
#include "conversions.h"

#include <fmt/format.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace asip::ros1 {

namespace {

ros::Time Stamp(double t) { return ros::Time(t < 0 ? 0.0 : t); }

void RequireFinite(double x, const char* what) {
  if (!std::isfinite(x)) throw std::runtime_error(fmt::format("{}: not a finite number", what));
}

// Where a float field named `name` starts in a point, and its size (4 or 8); -1 when absent.
struct FieldAt {
  int offset = -1;
  int bytes = 0;
};

FieldAt FindField(const sensor_msgs::PointCloud2& msg, const char* name) {
  for (const auto& f : msg.fields) {
    if (f.name != name) continue;
    if (f.datatype == sensor_msgs::PointField::FLOAT32) return {static_cast<int>(f.offset), 4};
    if (f.datatype == sensor_msgs::PointField::FLOAT64) return {static_cast<int>(f.offset), 8};
    throw std::runtime_error(fmt::format("PointCloud2 field {}: not float32 or float64", name));
  }
  throw std::runtime_error(fmt::format("PointCloud2 has no field {}", name));
}

double ReadFloat(const uint8_t* p, const FieldAt& f) {
  if (f.bytes == 4) {
    float x;
    std::memcpy(&x, p + f.offset, 4);
    return x;
  }
  double x;
  std::memcpy(&x, p + f.offset, 8);
  return x;
}

geometry_msgs::Quaternion ToMsg(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

}  // namespace

double YawOf(const Eigen::Quaterniond& q) {
  const Vec3 x = q * Vec3::UnitX();
  return std::atan2(x.y(), x.x());
}

Eigen::Quaterniond LevelAttitude(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
}

OdomState FromOdometry(const nav_msgs::Odometry& msg) {
  const auto& pp = msg.pose.pose.position;
  const auto& qq = msg.pose.pose.orientation;
  const auto& tw = msg.twist.twist.linear;
  for (double x : {pp.x, pp.y, pp.z, qq.x, qq.y, qq.z, qq.w, tw.x, tw.y, tw.z}) {
    RequireFinite(x, "Odometry");
  }
  Eigen::Quaterniond q(qq.w, qq.x, qq.y, qq.z);
  if (std::abs(q.norm() - 1.0) > 1e-2) {
    throw std::runtime_error(
        fmt::format("Odometry: orientation quaternion of length {:.3f}, not unit", q.norm()));
  }
  q.normalize();
  OdomState s;
  s.t = msg.header.stamp.toSec();
  s.p = Vec3(pp.x, pp.y, pp.z);
  s.v = q * Vec3(tw.x, tw.y, tw.z);
  s.q = q;
  s.yaw = YawOf(q);
  return s;
}

nav_msgs::Odometry ToOdometry(const OdomState& s, const std::string& world_frame,
                              const std::string& body_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = Stamp(s.t);
  m.header.frame_id = world_frame;
  m.child_frame_id = body_frame;
  m.pose.pose.position.x = s.p.x();
  m.pose.pose.position.y = s.p.y();
  m.pose.pose.position.z = s.p.z();
  const Eigen::Quaterniond q = LevelAttitude(s.yaw);
  m.pose.pose.orientation = ToMsg(q);
  const Vec3 v_body = q.conjugate() * s.v;
  m.twist.twist.linear.x = v_body.x();
  m.twist.twist.linear.y = v_body.y();
  m.twist.twist.linear.z = v_body.z();
  return m;
}

std::vector<Vec3> CloudPoints(const sensor_msgs::PointCloud2& msg,
                              const Eigen::Isometry3d& sensor_to_world) {
  const FieldAt fx = FindField(msg, "x"), fy = FindField(msg, "y"), fz = FindField(msg, "z");
  const size_t n = static_cast<size_t>(msg.width) * msg.height;
  const size_t need = static_cast<size_t>(msg.height) * msg.row_step;
  if (msg.row_step < static_cast<size_t>(msg.width) * msg.point_step || msg.data.size() < need) {
    throw std::runtime_error(
        fmt::format("PointCloud2: {} bytes of data for {} x {} points of {} bytes (row step {})",
                    msg.data.size(), msg.width, msg.height, msg.point_step, msg.row_step));
  }
  for (const FieldAt& f : {fx, fy, fz}) {
    if (f.offset + f.bytes > static_cast<int>(msg.point_step)) {
      throw std::runtime_error("PointCloud2: a field lies beyond the point step");
    }
  }
  std::vector<Vec3> out;
  out.reserve(n);
  for (uint32_t r = 0; r < msg.height; ++r) {
    const uint8_t* row = msg.data.data() + static_cast<size_t>(r) * msg.row_step;
    for (uint32_t c = 0; c < msg.width; ++c) {
      const uint8_t* p = row + static_cast<size_t>(c) * msg.point_step;
      const Vec3 q(ReadFloat(p, fx), ReadFloat(p, fy), ReadFloat(p, fz));
      if (q.allFinite()) out.push_back(sensor_to_world * q);
    }
  }
  return out;
}

Scan ScanFromCloud(const sensor_msgs::PointCloud2& msg, const Eigen::Isometry3d& sensor_to_world,
                   double range_min_m, double range_max_m) {
  Scan scan;
  scan.origin = sensor_to_world.translation();
  scan.max_range = range_max_m;
  const std::vector<Vec3> pts = CloudPoints(msg, sensor_to_world);
  scan.rays_cast = static_cast<int>(pts.size());
  for (const Vec3& q : pts) {
    const double r = (q - scan.origin).norm();
    if (r < range_min_m || r > range_max_m) continue;
    scan.points.push_back(q);
    scan.hit.push_back(1);
  }
  return scan;
}

sensor_msgs::PointCloud2 CloudFromScan(const Scan& scan, const Eigen::Isometry3d& world_to_frame,
                                       const std::string& frame, double stamp_s) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  for (int i = 0; i < 3; ++i) {
    sensor_msgs::PointField f;
    f.name = std::string(1, static_cast<char>('x' + i));
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.point_step = 12;
  m.height = 1;
  m.is_dense = true;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.hit[i]) continue;
    const Vec3 q = world_to_frame * scan.points[i];
    const float xyz[3] = {static_cast<float>(q.x()), static_cast<float>(q.y()),
                          static_cast<float>(q.z())};
    const size_t at = m.data.size();
    m.data.resize(at + 12);
    std::memcpy(m.data.data() + at, xyz, 12);
  }
  m.width = static_cast<uint32_t>(m.data.size() / 12);
  m.row_step = static_cast<uint32_t>(m.data.size());
  return m;
}

Intrinsics FromCameraInfo(const sensor_msgs::CameraInfo& msg) {
  Intrinsics k{msg.K[0],
               msg.K[4],
               msg.K[2],
               msg.K[5],
               static_cast<int>(msg.width),
               static_cast<int>(msg.height)};
  if (!(k.fx > 0) || !(k.fy > 0)) {
    throw std::runtime_error(fmt::format("CameraInfo: focal length fx = {}, fy = {}", k.fx, k.fy));
  }
  if (k.width <= 0 || k.height <= 0) {
    throw std::runtime_error(
        fmt::format("CameraInfo: image size {} x {} px", msg.width, msg.height));
  }
  return k;
}

Scan ScanFromDepthImage(const sensor_msgs::Image& msg, const Intrinsics& k,
                        const Eigen::Isometry3d& camera_to_world, double range_min_m,
                        double range_max_m, int stride) {
  namespace enc = sensor_msgs::image_encodings;
  const bool mm = msg.encoding == enc::TYPE_16UC1 || msg.encoding == enc::MONO16;
  const bool m32 = msg.encoding == enc::TYPE_32FC1;
  if (!mm && !m32) {
    throw std::runtime_error(
        fmt::format("depth image: encoding {} (expected 16UC1 or 32FC1)", msg.encoding));
  }
  const size_t px = mm ? 2 : 4;
  if (static_cast<int>(msg.width) != k.width || static_cast<int>(msg.height) != k.height ||
      msg.step < msg.width * px || msg.data.size() < static_cast<size_t>(msg.step) * msg.height) {
    throw std::runtime_error(
        fmt::format("depth image: {} x {} px, step {}, {} bytes; the camera info says {} x {} px",
                    msg.width, msg.height, msg.step, msg.data.size(), k.width, k.height));
  }
  if (msg.is_bigendian) throw std::runtime_error("depth image: big-endian data");
  Scan scan;
  scan.origin = camera_to_world.translation();
  scan.max_range = range_max_m;
  const int s = std::max(1, stride);
  for (uint32_t v = 0; v < msg.height; v += s) {
    const uint8_t* row = msg.data.data() + static_cast<size_t>(v) * msg.step;
    for (uint32_t u = 0; u < msg.width; u += s) {
      ++scan.rays_cast;
      double d;
      if (mm) {
        uint16_t raw;
        std::memcpy(&raw, row + u * px, 2);
        d = raw * 1e-3;
      } else {
        float raw;
        std::memcpy(&raw, row + u * px, 4);
        d = raw;
      }
      if (!std::isfinite(d) || d <= 0) continue;
      const Vec3 ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double r = d * ray.norm();
      if (r < range_min_m || r > range_max_m) continue;
      scan.points.push_back(camera_to_world * (d * ray));
      scan.hit.push_back(1);
    }
  }
  return scan;
}

Intrinsics IntrinsicsOf(const DepthCameraModel& m) {
  Intrinsics k;
  k.width = m.width;
  k.height = m.height;
  k.fx = 0.5 * m.width / std::tan(0.5 * DegToRad(m.hfov_deg));
  k.fy = 0.5 * m.height / std::tan(0.5 * DegToRad(m.vfov_deg));
  k.cx = 0.5 * m.width - 0.5;
  k.cy = 0.5 * m.height - 0.5;
  return k;
}

sensor_msgs::CameraInfo ToCameraInfo(const Intrinsics& k, const std::string& frame,
                                     double stamp_s) {
  sensor_msgs::CameraInfo m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  m.width = static_cast<uint32_t>(k.width);
  m.height = static_cast<uint32_t>(k.height);
  m.distortion_model = "plumb_bob";
  m.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  m.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

Eigen::Isometry3d BodyToWorldFrame(const Vec3& p, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  t.translation() = p;
  return t;
}

Eigen::Isometry3d OpticalToWorld(const CameraPose& pose) {
  // Optical axes in the sensor frame (x forward, y left, z up): x right, y down, z forward.
  Eigen::Matrix3d optical_to_sensor;
  optical_to_sensor.col(0) = -Vec3::UnitY();
  optical_to_sensor.col(1) = -Vec3::UnitZ();
  optical_to_sensor.col(2) = Vec3::UnitX();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      (Eigen::AngleAxisd(pose.yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(-pose.pitch, Vec3::UnitY()))
          .toRotationMatrix() *
      optical_to_sensor;
  t.translation() = pose.p;
  return t;
}

Eigen::Isometry3d FromTransform(const geometry_msgs::Transform& msg) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(msg.rotation.w, msg.rotation.x, msg.rotation.y, msg.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Vec3(msg.translation.x, msg.translation.y, msg.translation.z);
  return t;
}

geometry_msgs::TransformStamped ToTransformStamped(const Eigen::Isometry3d& child_to_parent,
                                                   const std::string& parent,
                                                   const std::string& child, double stamp_s) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = child_to_parent.translation().x();
  m.transform.translation.y = child_to_parent.translation().y();
  m.transform.translation.z = child_to_parent.translation().z();
  const Eigen::Quaterniond q(child_to_parent.rotation());
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  m.transform.rotation.w = q.w();
  return m;
}

sensor_msgs::Image DepthImageFromScan(const Scan& scan, const Intrinsics& k,
                                      const Eigen::Isometry3d& camera_to_world,
                                      const std::string& frame, double stamp_s) {
  sensor_msgs::Image m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  m.width = static_cast<uint32_t>(k.width);
  m.height = static_cast<uint32_t>(k.height);
  m.encoding = sensor_msgs::image_encodings::TYPE_32FC1;
  m.is_bigendian = 0;
  m.step = m.width * 4;
  std::vector<float> depth(static_cast<size_t>(k.width) * k.height, 0.0f);
  const Eigen::Isometry3d world_to_camera = camera_to_world.inverse();
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.hit[i]) continue;
    const Vec3 q = world_to_camera * scan.points[i];
    if (q.z() <= 0) continue;
    const long u = std::lround(k.fx * q.x() / q.z() + k.cx);
    const long v = std::lround(k.fy * q.y() / q.z() + k.cy);
    if (u < 0 || v < 0 || u >= k.width || v >= k.height) continue;
    depth[static_cast<size_t>(v) * k.width + u] = static_cast<float>(q.z());
  }
  m.data.resize(depth.size() * 4);
  std::memcpy(m.data.data(), depth.data(), m.data.size());
  return m;
}

geometry_msgs::PoseStamped ToPoseSetpoint(const TrajectorySample& s, const std::string& frame,
                                          double stamp_s) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  m.pose.position.x = s.p.x();
  m.pose.position.y = s.p.y();
  m.pose.position.z = s.p.z();
  m.pose.orientation = ToMsg(LevelAttitude(s.yaw));
  return m;
}

geometry_msgs::TwistStamped ToTwistSetpoint(const TrajectorySample& s, double yaw_rate,
                                            const std::string& frame, double stamp_s) {
  geometry_msgs::TwistStamped m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  m.twist.linear.x = s.v.x();
  m.twist.linear.y = s.v.y();
  m.twist.linear.z = s.v.z();
  m.twist.angular.z = yaw_rate;
  return m;
}

trajectory_msgs::MultiDOFJointTrajectory ToTrajectory(const std::vector<TrajectorySample>& ref,
                                                      const std::string& frame, double stamp_s) {
  trajectory_msgs::MultiDOFJointTrajectory m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  m.joint_names = {"base_link"};
  const double t0 = ref.empty() ? 0.0 : ref.front().t;
  for (const TrajectorySample& s : ref) {
    trajectory_msgs::MultiDOFJointTrajectoryPoint pt;
    geometry_msgs::Transform tf;
    tf.translation.x = s.p.x();
    tf.translation.y = s.p.y();
    tf.translation.z = s.p.z();
    tf.rotation = ToMsg(LevelAttitude(s.yaw));
    geometry_msgs::Twist v;
    v.linear.x = s.v.x();
    v.linear.y = s.v.y();
    v.linear.z = s.v.z();
    pt.transforms.push_back(tf);
    pt.velocities.push_back(v);
    pt.time_from_start = ros::Duration(s.t - t0);
    m.points.push_back(pt);
  }
  return m;
}

nav_msgs::Path ToPath(const std::vector<Vec3>& points, const std::vector<double>& yaws,
                      const std::string& frame, double stamp_s) {
  nav_msgs::Path m;
  m.header.stamp = Stamp(stamp_s);
  m.header.frame_id = frame;
  for (size_t i = 0; i < points.size(); ++i) {
    TrajectorySample s;
    s.p = points[i];
    s.yaw = i < yaws.size() ? yaws[i] : 0.0;
    m.poses.push_back(ToPoseSetpoint(s, frame, stamp_s));
  }
  return m;
}

}  // namespace asip::ros1
