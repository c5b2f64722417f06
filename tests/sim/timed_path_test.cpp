// The cluster trajectory's time law: hand-computed profiles on a straight line, the speed limits
// of a yaw turn, of a curve and of a capture speed, the start in motion, and the reference.
#include "sim/timed_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace asip {
namespace {

// Points every `step` m from a to b.
std::vector<Vec3> Line(const Vec3& a, const Vec3& b, double step) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  std::vector<Vec3> out;
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return out;
}

TEST(TimedPath, RestToRestOnALineIsTheTrapezoid) {
  // 4 m at v_max 1, a_max 1: 1 s up (0.5 m), 3 s at 1 m/s, 1 s down.
  const TimedPath p(Line(Vec3(0, 0, 1), Vec3(4, 0, 1), 0.1), {}, {}, UavLimits{});
  EXPECT_NEAR(p.length(), 4.0, 1e-12);
  EXPECT_NEAR(p.duration(), 5.0, 1e-9);
  EXPECT_NEAR(p.SpeedAt(2.0), 1.0, 1e-12);
  EXPECT_NEAR(p.SpeedAt(0.125), std::sqrt(2 * 0.125), 1e-9);  // v^2 = 2 a s
  EXPECT_NEAR(p.TimeAt(0.5), 1.0, 1e-9);
  EXPECT_NEAR(p.TimeAt(3.5), 4.0, 1e-9);
  EXPECT_NEAR(p.ArcAt(2.5), 2.0, 1e-9);
  EXPECT_NEAR(p.ArcAt(p.TimeAt(0.37)), 0.37, 1e-9);
}

TEST(TimedPath, YawTurnLimitsTheSpeed) {
  // 1.6 rad over 1 m at 0.8 rad/s: no faster than 0.8 x 1 / 1.6 = 0.5 m/s.
  UavLimits uav;
  const TimedPath p(Line(Vec3(0, 0, 1), Vec3(1, 0, 1), 0.05), {{1.0, 1.6}}, {}, uav);
  EXPECT_NEAR(p.SpeedAt(0.5), 0.5, 1e-9);
  EXPECT_NEAR(p.YawAt(0.5), 0.8, 1e-12);
  // The yaw never turns faster than the limit along the law.
  for (double t = 0; t + 0.01 < p.duration(); t += 0.01) {
    const double dyaw = std::abs(p.YawAt(p.ArcAt(t + 0.01)) - p.YawAt(p.ArcAt(t)));
    EXPECT_LE(dyaw / 0.01, uav.yaw_rate_max_rad_s + 1e-6) << t;
  }
  // The shorter way round: from 3 to -3 rad is 0.28 rad, not 6.
  const TimedPath q(Line(Vec3(0, 0, 1), Vec3(1, 0, 1), 0.05), {{1.0, -3.0}}, {}, uav,
                    {1.0, 0.0, 0.0, 3.0});
  EXPECT_NEAR(std::abs(WrapAngle(q.YawAt(0.5) - 3.0)), 0.5 * (2 * M_PI - 6.0), 1e-9);
}

TEST(TimedPath, CurveAndCaptureSpeedLimitTheSpeed) {
  // Half a circle of radius 2 m sampled every 1 deg, lateral acceleration 0.125 m/s^2:
  // v <= sqrt(a_lat r) = 0.5 m/s.
  std::vector<Vec3> arc;
  for (int k = 0; k <= 180; ++k) {
    const double a = k * M_PI / 180;
    arc.push_back(Vec3(2 * std::cos(a), 2 * std::sin(a), 1));
  }
  TimedPathOptions o;
  o.lateral_accel_m_s2 = 0.125;
  const TimedPath p(arc, {}, {}, UavLimits{}, o);
  EXPECT_NEAR(p.SpeedAt(p.length() / 2), 0.5, 1e-3);
  // A capture speed of 0.2 m/s at the middle of a line, the law reaching it under a_max.
  const TimedPath c(Line(Vec3(0, 0, 1), Vec3(6, 0, 1), 0.1), {}, {{3.0, 0.2}}, UavLimits{});
  EXPECT_NEAR(c.SpeedAt(3.0), 0.2, 1e-9);
  EXPECT_NEAR(c.SpeedAt(2.7), std::sqrt(0.04 + 0.6), 1e-6);  // v^2 = 0.2^2 + 2 a d
  EXPECT_NEAR(c.SpeedAt(1.5), 1.0, 1e-12);                   // v_max beyond
}

TEST(TimedPath, StartsInMotionAndSamplesTheReferenceFromTheProjection) {
  TimedPathOptions o;
  o.start_speed_m_s = 0.8;
  TimedPath p(Line(Vec3(0, 0, 1), Vec3(10, 0, 1), 0.1), {}, {}, UavLimits{}, o);
  EXPECT_NEAR(p.SpeedAt(0.0), 0.8, 1e-12);
  for (double x : {1.5, 3.0, 4.5}) p.Advance(Vec3(x, 0.3, 1));  // 2 m look-ahead at a time
  p.Advance(Vec3(5.02, 0.3, 1));
  EXPECT_NEAR(p.progress(), 5.02, 1e-9);
  const std::vector<MpcState> ref = p.Reference(10, 0.1, 1e9);
  ASSERT_EQ(ref.size(), 11u);
  EXPECT_NEAR(ref[0].p.x(), 5.02, 1e-9);
  EXPECT_NEAR(ref[10].p.x(), 6.02, 1e-9);  // 1 s at 1 m/s
  EXPECT_NEAR(ref[3].v.x(), 1.0, 1e-9);
  // A cap runs the law more slowly.
  const std::vector<MpcState> slow = p.Reference(10, 0.1, 0.3);
  EXPECT_NEAR(slow[10].p.x(), 5.32, 1e-9);
  EXPECT_NEAR(slow[5].v.norm(), 0.3, 1e-9);
  EXPECT_THROW(TimedPath({}, {}, {}, UavLimits{}), std::invalid_argument);
}

}  // namespace
}  // namespace asip
