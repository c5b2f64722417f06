// The link watch while the odometry is lost, driven step by step with hand-made states and
// scans: dead reckoning on the IMU (a gust is felt and braked against), keeping off the newest
// LiDAR scan's returns, the blind landing on the downward range sensor, and the landing's new
// place when the odometry returns.
#include "sim/link_watch.h"

#include <gtest/gtest.h>

#include "sim/live_maps.h"
#include "testing/scenes.h"

namespace asip {
namespace {

constexpr double kDt = 0.02;  // the default physics step [s]

// The default options without the depth camera, whose images the steps leave out.
SimOptions WithoutDepth() {
  SimOptions o;
  o.sensors.depth_hz = 0;
  return o;
}

// A watch over a 12 x 6 m room's live maps, observed step by step.
class BlindWatch : public ::testing::Test {
 protected:
  BlindWatch()
      : o_(WithoutDepth()),
        room_(test::RectRoom(12, 6)),
        maps_(room_, o_),
        watch_(o_, &maps_, true) {}

  // One step at time t with the odometry `age` s old (0: fresh); the IMU reads `imu`, or is
  // absent when `has_imu` is false. The scans of the step go in before.
  LinkWatch::Action Step(double t, double age, const Vec3& imu, bool has_imu = true) {
    VehicleState s;
    s.t = t;
    s.p = Vec3(6, 3, 1.5);
    s.odom_age_s = age;
    s.imu_accel = imu;
    s.has_imu = has_imu;
    return watch_.Observe(s, Vec3::Zero());
  }
  // A LiDAR scan from `origin` with returns at the given offsets.
  void Lidar(const Vec3& origin, const std::vector<Vec3>& offsets) {
    watch_.Insert(ScanOf(origin, offsets), ScanSink::Sensor::kLidar);
  }
  void Down(const Vec3& origin, double height) {
    watch_.Insert(ScanOf(origin, {Vec3(0.3, 0, -height - 0.2), Vec3(0, 0, -height)}),
                  ScanSink::Sensor::kDown);
  }
  static Scan ScanOf(const Vec3& origin, const std::vector<Vec3>& offsets) {
    Scan scan;
    scan.origin = origin;
    for (const Vec3& d : offsets) {
      scan.points.push_back(origin + d);
      scan.hit.push_back(1);
    }
    scan.rays_cast = static_cast<int>(offsets.size());
    scan.max_range = 10.0;
    return scan;
  }
  // Fresh steps up to time t, then blind steps from t, the IMU reading `imu` while blind.
  double FreshThenBlind(double t_fresh, double blind_s, const Vec3& imu, bool has_imu = true) {
    double t = 0.0;
    for (; t < t_fresh; t += kDt) {
      Lidar(Vec3(6, 3, 1.5), {Vec3(3, 0, 0)});
      Step(t, 0.0, Vec3::Zero());
    }
    const double lost_at = t;
    for (; t < lost_at + blind_s; t += kDt) Step(t, t - lost_at + kDt, imu, has_imu);
    return t;
  }

  SimOptions o_;
  Scene room_;
  LiveMaps maps_;
  LinkWatch watch_;
};

TEST_F(BlindWatch, ACarriesTheGustFeltByTheImuAndBrakesAgainstIt) {
  // Blind for 1 s in a 0.5 m/s^2 gust along +x: the dead reckoning has the UAV moving at
  // 0.5 m/s, and the hold brakes against that (Kd 2.5 per m/s, on top of the pull back).
  FreshThenBlind(1.0, 1.0, Vec3(0.5, 0, 0));
  EXPECT_EQ(watch_.action(), LinkWatch::Action::kHold);
  EXPECT_LT(watch_.Input().x(), -1.0 + 1e-9);  // -(2 * 0.25 + 2.5 * 0.5), clamped to a_max
  EXPECT_NEAR(watch_.Input().y(), 0.0, 1e-12);
}

TEST_F(BlindWatch, WithoutAnImuItReckonsOnItsOwnInputs) {
  FreshThenBlind(1.0, 1.0, Vec3(0.5, 0, 0), /*has_imu=*/false);
  EXPECT_EQ(watch_.action(), LinkWatch::Action::kHold);
  EXPECT_NEAR(watch_.Input().norm(), 0.0, 1e-12);  // its inputs were 0: it believes it is still
}

TEST_F(BlindWatch, KeepsOffTheNearestReturnAtItsHeight) {
  const double t = FreshThenBlind(1.0, 0.5, Vec3::Zero());
  ASSERT_EQ(watch_.action(), LinkWatch::Action::kHold);
  EXPECT_NEAR(watch_.Input().norm(), 0.0, 1e-12);
  // A return 0.3 m to +y at the sensor's height: the hold point moves to radius + 0.2 = 0.5 m
  // from it, 0.2 m to -y; the pull is 2 * 0.2 = 0.4 m/s^2. A nearer return above the UAV (the
  // ceiling) is left alone.
  Lidar(Vec3(6, 3, 1.5), {Vec3(0, 0.3, 0.1), Vec3(0, 0, 0.35), Vec3(2, 0, 0)});
  Step(t, 0.5 + kDt, Vec3::Zero());
  EXPECT_NEAR(watch_.Input().y(), -0.4, 1e-9);
  EXPECT_NEAR(watch_.Input().x(), 0.0, 1e-9);
}

TEST_F(BlindWatch, LandsBlindOnTheDownwardRangeSensorAndAgainInPlaceWhenTheOdometryReturns) {
  double t = FreshThenBlind(1.0, 5.1, Vec3::Zero());
  ASSERT_EQ(watch_.action(), LinkWatch::Action::kLand);
  // 1.2 m over the floor by the down sensor: descending at the landing speed, 0.3 m/s, from
  // rest (the descent's gain, 2 per s).
  Down(Vec3(6, 3, 1.5), 1.2);
  Step(t, 5.1 + kDt, Vec3::Zero());
  EXPECT_NEAR(watch_.Input().z(), -0.6, 1e-9);
  // At radius + 0.05 = 0.35 m over the floor and at rest: landed.
  Down(Vec3(6, 3, 1.5), 0.35);
  t += kDt;
  Step(t, 5.1 + 2 * kDt, Vec3::Zero());
  EXPECT_EQ(watch_.stop_reason().rfind("odometry lost for more than 5 s: landed in place at", 0),
            0u)
      << watch_.stop_reason();
}

TEST_F(BlindWatch, ALandingGoesOnWhereTheReturnedOdometryPutsTheUav) {
  double t = FreshThenBlind(1.0, 5.1, Vec3(0.2, 0, 0));  // drifting along +x while blind
  ASSERT_EQ(watch_.action(), LinkWatch::Action::kLand);
  // Back: the state says (6, 3, 1.5), at rest: the landing stays there, no pull sideways.
  t += kDt;
  VehicleState s;
  s.t = t;
  s.p = Vec3(6, 3, 1.5);
  watch_.Observe(s, Vec3::Zero());
  EXPECT_EQ(watch_.action(), LinkWatch::Action::kLand);
  EXPECT_NEAR(watch_.Input().x(), 0.0, 1e-9);
  EXPECT_NEAR(watch_.Input().y(), 0.0, 1e-9);
  EXPECT_LT(watch_.Input().z(), 0.0);
}

}  // namespace
}  // namespace asip
